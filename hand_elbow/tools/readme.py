"""The README's numbers, rendered from the program's outputs (``hand-elbow readme``).

The README carries marked blocks::

    <!-- begin generated: NAME (hand-elbow readme) -->
    ...
    <!-- end generated: NAME -->

and everything between the two markers is rendered here, never typed in:

- ``validation``, ``hand-moment-arms``, ``elbow-validation``: from the ``summary.json`` that
  ``hand_elbow.validation.run`` writes (run into a temporary folder, about 6 s, or read from
  a given file);
- ``performance-build``, ``performance-recruitment``, ``performance-elbow``,
  ``performance-pipeline``, ``performance-envs``, ``static-postures``, ``fuzz``: from
  ``benchmarks/results/<name>.json`` (``hand_elbow.tools.benchmark``): numbers, machine, date
  and command;
- ``real-recordings``: from ``benchmarks/results/real_recording/<run>/`` (the summaries
  ``benchmarks/real_recording.py`` writes);
- ``performance-studies``, ``study-elbow-stability``: from the benchmarks ``studies`` and
  ``elbow-stability``; ``study-sensitivity``: from the benchmark ``sensitivity`` and the
  committed study run ``benchmarks/results/studies/sensitivity/summary.json``;
  ``study-perineal``: from ``benchmarks/results/studies/perineal-protection/summary.json``;
- ``references``: from ``datasets/references.csv``.

``update`` rewrites the blocks of a README (atomically) and returns the names of the blocks
that changed; ``check=True`` only reports them. Blocks are rendered deterministically (no
timings in the validation blocks, fixed rounding), so a staleness test can compare them.
"""

from __future__ import annotations

import csv
import json
import math
import re
import statistics
import tempfile
from collections.abc import Callable, Iterable
from pathlib import Path

from hand_elbow.datasets import DATA_DIR
from hand_elbow.formats.atomic import write_text

REPO_DIR = DATA_DIR.parent
README = REPO_DIR / "README.md"
RESULTS_DIR = REPO_DIR / "benchmarks" / "results"
REFERENCES = DATA_DIR / "references.csv"
BENCH_SCHEMA = 1

_BEGIN = re.compile(r"^<!-- begin generated: (?P<name>[a-z0-9-]+) \(hand-elbow readme\) -->$")
_END = re.compile(r"^<!-- end generated: (?P<name>[a-z0-9-]+) -->$")


def begin_marker(name: str) -> str:
    return f"<!-- begin generated: {name} (hand-elbow readme) -->"


def end_marker(name: str) -> str:
    return f"<!-- end generated: {name} -->"


# --------------------------------------------------------------------------- block parsing


def blocks(text: str, where: str = "README") -> dict[str, tuple[int, int]]:
    """The generated blocks of ``text``: name -> (first, last) line index of the content
    between the markers (``last`` exclusive). ``ValueError`` naming the line for an unclosed,
    nested, mismatched or repeated block."""
    lines = text.split("\n")
    found: dict[str, tuple[int, int]] = {}
    open_name, start = None, 0
    for i, line in enumerate(lines):
        b, e = _BEGIN.match(line.strip()), _END.match(line.strip())
        if b:
            if open_name:
                raise ValueError(f"{where} line {i + 1}: block {b['name']!r} begins inside "
                                 f"block {open_name!r} (nested blocks are not allowed)")
            if b["name"] in found:
                raise ValueError(f"{where} line {i + 1}: block {b['name']!r} appears twice")
            open_name, start = b["name"], i + 1
        elif e:
            if e["name"] != open_name:
                raise ValueError(f"{where} line {i + 1}: end of block {e['name']!r} without "
                                 f"its begin marker (open: {open_name!r})")
            found[open_name] = (start, i)
            open_name = None
    if open_name:
        raise ValueError(f"{where}: block {open_name!r} (line {start}) has no end marker "
                         f"{end_marker(open_name)!r}")
    return found


# --------------------------------------------------------------------------- formatting


def _num(value: float, digits: int = 3) -> str:
    """``value`` to ``digits`` significant digits, thousands separated; 0 below 1e-9 (the
    round-off of quantities that are zero)."""
    if isinstance(value, int) and not isinstance(value, bool):
        return f"{value:,}"
    if abs(value) < 1e-9:
        return "0"
    exponent = math.floor(math.log10(abs(value)))
    if exponent >= digits - 1:
        return f"{round(value, digits - 1 - exponent):,.0f}"
    return f"{value:,.{digits - 1 - exponent}f}"


def _plural(n: int, word: str) -> str:
    return f"{n:,} {word}" + ("" if n == 1 else "s")


def _value(value: object, unit: str = "") -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int | float):
        return f"{_num(value)} {unit}".strip()
    return f"{value} {unit}".strip()


def _span(values: Iterable[float], digits: int = 3) -> str:
    """One value, or the range ``low-high`` of several (runs of a benchmark)."""
    values = list(values)
    low, high = _num(min(values), digits), _num(max(values), digits)
    return low if low == high else f"{low}-{high}"


def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    out += ["| " + " | ".join(cell.replace("|", "\\|") for cell in row) + " |" for row in rows]
    return out


def _field(record: dict, path: str, where: str) -> object:
    """``record[a][b]...`` for ``path`` ``"a.b"``; ``ValueError`` naming ``where`` and the
    missing field."""
    value: object = record
    for key in path.split("."):
        if not isinstance(value, dict) or key not in value:
            raise ValueError(f"{where}: no field {path!r} (the renderer reads it; regenerate "
                             "the file, or update hand_elbow/tools/readme.py)")
        value = value[key]
    return value


# --------------------------------------------------------------------------- validation


def validation_summary(summary: str | Path | None = None) -> dict[str, dict]:
    """The validation ``summary.json``: read from ``summary`` if given, else written by
    ``hand_elbow.validation.run`` (every experiment, the reference model) into a temporary
    folder and read back."""
    if summary is not None:
        path = Path(summary)
        try:
            return json.loads(path.read_text())
        except FileNotFoundError:
            raise ValueError(f"{path}: no such validation summary file") from None
        except json.JSONDecodeError as exc:
            raise ValueError(f"{path}: not valid JSON ({exc})") from None
    from hand_elbow import validation

    with tempfile.TemporaryDirectory() as tmp:
        validation.run(None, tmp)
        return json.loads((Path(tmp) / "summary.json").read_text())


def _last_line(entry: dict) -> str:
    """The last line of a failed experiment's error (the exception)."""
    lines = str(entry.get("error", "")).strip().splitlines()
    return lines[-1] if lines else "no error text"


def _basis(metric: dict) -> str:
    return metric.get("basis", "published")


def _band(metric: dict) -> str:
    """The band as the validation report words it, with its kind (published, this project's
    own, holding by construction)."""
    basis, band = _basis(metric), metric.get("band", "")
    if basis == "construction":
        return f"holds by construction: {band}"
    if basis == "own":
        return f"this project's band, not published: {band}"
    return band or "no band"


def _verdict(metric: dict) -> str:
    if _basis(metric) == "construction":
        return "by construction" if metric["passed"] else "by construction: NOT HOLDING"
    return "-" if metric["passed"] is None else ("yes" if metric["passed"] else "**no**")


def _counted(metric: dict) -> bool:
    """Counted among the judged metrics: it has a band and does not hold by construction
    (the rule of ``hand_elbow.validation.experiment.Metric.judged``)."""
    return metric["passed"] is not None and _basis(metric) != "construction"


def experiment_counts(name: str, entry: dict) -> dict[str, int]:
    """Passes and judged metrics of one experiment (by kind of band), the by-construction and
    reported-only ones, counted from its metrics; ``ValueError`` when they disagree with the
    experiment's own ``passed``/``judged`` (the counting rule changed: update this module)."""
    metrics = _field(entry, "metrics", f"summary.json {name}")
    counted = [m for m in metrics if _counted(m)]
    out = {"passed": sum(m["passed"] is True for m in counted), "judged": len(counted),
           "passed_published": sum(m["passed"] is True for m in counted
                                   if _basis(m) == "published"),
           "judged_published": sum(_basis(m) == "published" for m in counted),
           "construction": sum(_basis(m) == "construction" for m in metrics),
           "reported": sum(m["passed"] is None for m in metrics), "metrics": len(metrics)}
    for key in ("passed", "judged"):
        if key in entry and entry[key] != out[key]:
            raise ValueError(f"summary.json {name}: {key} = {entry[key]}, but its metrics "
                             f"count {out[key]}: the counting rule of hand_elbow.validation "
                             "changed; update hand_elbow/tools/readme.py")
    return out


def render_validation(summary: dict[str, dict]) -> str:
    """The overview table: per experiment, the metrics inside their band out of those judged,
    and the ones not counted."""
    rows = []
    for name, entry in summary.items():
        title = entry.get("title", name)
        if entry.get("status") == "failed":
            rows.append([f"{title} (`{name}`)", f"**failed**: {_last_line(entry)}", "", "",
                         ""])
            continue
        c = experiment_counts(name, entry)
        own = c["judged"] - c["judged_published"]
        rows.append([f"{title} (`{name}`)",
                     f"{c['passed']} of {c['judged']}" if c["judged"] else "none judged",
                     f"{c['passed_published']} of {c['judged_published']}"
                     + (f" (+ {c['passed'] - c['passed_published']} of {own} against this "
                        "project's own bands)" if own else ""),
                     str(c["construction"]), str(c["reported"])])
    totals = [experiment_counts(n, e) for n, e in summary.items() if e.get("status") != "failed"]
    lines = _table(["experiment", "inside their band / judged", "inside a published band",
                    "by construction (not counted)", "reported, not judged"], rows)
    lines += ["", f"In all {sum(t['passed'] for t in totals)} of "
              f"{sum(t['judged'] for t in totals)} judged metrics are inside their band. "
              "These are the counts `hand-elbow validate --out DIR` prints and writes to "
              "`DIR/summary.json` (`passed` / `judged` per experiment): a metric is judged when "
              "it has a band, published or this project's own (labelled so in the report); a "
              "metric that holds by construction is reported but never counted as a pass, and "
              "one without a band is reported only."]
    return "\n".join(lines)


def _groups(metrics: list[dict]) -> list[tuple[str, list[dict]]]:
    """Metrics grouped by the text before the first comma of their names (one check in
    several configurations), in order."""
    out: dict[str, list[dict]] = {}
    for m in metrics:
        out.setdefault(m["name"].split(",")[0], []).append(m)
    return list(out.items())


def _label(name: str) -> str:
    """The part of a metric name after the first comma, without parentheses (which may hold
    measured costs that change from run to run)."""
    rest = name.split(",", 1)[1] if "," in name else name
    return re.sub(r"\s*\([^)]*\)", "", rest).strip()


def render_hand_moment_arms(summary: dict[str, dict]) -> str:
    """The hand moment-arm counts in words: the pairs inside their band, and what else the
    experiment's count (as ``validate`` prints it) contains."""
    where = "summary.json hand-moment-arms"
    entry = _field(summary, "hand-moment-arms", "summary.json")
    if entry.get("status") == "failed":
        return f"The hand moment-arm experiment failed: {_last_line(entry)}"
    s = _field(entry, "summary", where)
    pairs, inside = int(_field(s, "pairs", where)), int(_field(s, "inside", where))
    wrong = int(_field(s, "extrinsic_wrong_sign", where))
    clear = int(_field(s, "clear_sign_failures", where))
    before = (int(_field(s, "previous_inside", where)), int(_field(s, "previous_pairs", where)))
    metrics = entry["metrics"]
    # The experiment lists one metric per pair first, then its further checks.
    pair_metrics, others = metrics[:pairs], metrics[pairs:]
    if sum(m["passed"] is True for m in pair_metrics) != inside:
        raise ValueError(f"{where}: the first {pairs} metrics are not the pairs (their passes "
                         f"differ from summary.inside = {inside}); update "
                         "hand_elbow/tools/readme.py")
    c = experiment_counts("hand-moment-arms", entry)
    sign = ("no extrinsic muscle has" if wrong == 0 else
            f"{wrong} extrinsic muscle{'s have' if wrong > 1 else ' has'}")
    parts, reported = [], []
    for prefix, group in _groups(others):
        unit = group[0]["unit"]
        n_in = sum(m["passed"] is True for m in group if _counted(m))
        n_judged = sum(_counted(m) for m in group)
        values = [_value(m["value"], unit) for m in group]
        band = _band(group[0])
        if not n_judged:
            labels = ", ".join(_label(m["name"]) for m in group)
            shown = (f"{values[0]} in each" if len(set(values)) == 1 else " / ".join(values))
            reported.append(f"{prefix}" + (f" in {labels}" if len(group) > 1 else "")
                            + f": {shown} ({band})")
        elif len(group) == 1:
            verdict = ("inside" if n_in else "outside") if n_judged else "not judged"
            parts.append(f"{prefix}: {values[0]} (band: {band}; {verdict})")
        else:
            labels = ", ".join(_label(m["name"]) for m in group)
            shown = (f"{values[0]} in each" if len(set(values)) == 1 else " / ".join(values))
            parts.append(f"{prefix} in {labels}: {shown} (band: {band}; {n_in} of {n_judged} "
                         "inside)")
    return (f"The hand moment arms: **{inside} of {pairs} muscle-DOF pairs "
            f"({round(100 * inside / pairs)} %) fall inside 1 SD (wrist: inside the reported "
            f"range)**, each pair the model's mean over the study's range of motion (the wave-1 "
            f"model: {before[0]} of {before[1]}); {sign} the wrong sign at a joint it crosses, "
            f"and {clear or 'no'} pair{'' if clear == 1 else 's'} whose experimental mean lies "
            f"more than 2 SD from zero {'has' if clear == 1 else 'have'} a model moment arm of "
            f"the other sign or below 1 mm. `hand-elbow validate` counts {c['passed']} "
            f"of {c['judged']} for this experiment, because besides the {pairs} pairs it judges "
            + "; ".join(parts) + "."
            + (" Reported, not judged: " + "; ".join(reported) + "." if reported else ""))


def _load_displacement_rows(s: dict) -> list[list[str]]:
    """``<state>_<angle>deg_change_at_<+-2>nm_deg`` summary entries as rows per state and
    flexion angle: the varus/valgus angle change at the valgus and the varus moment."""
    pattern = re.compile(r"^(?P<state>.+)_(?P<angle>\d+)deg_change_at_(?P<m>[+-][\d.]+)nm_deg$")
    table: dict[tuple[str, int], dict[float, float]] = {}
    for key, value in s.items():
        match = pattern.match(key)
        if match:
            table.setdefault((match["state"], int(match["angle"])), {})[
                float(match["m"])] = float(value)
    moments = sorted({m for v in table.values() for m in v}, reverse=True)
    rows = [[state, f"{angle} deg",
             *(_value(v[m], "deg") if m in v else "-" for m in moments)]
            for (state, angle), v in sorted(table.items(), key=lambda kv: kv[0][1])]
    sense = {True: " (valgus)", False: " (varus)"}
    return [[f"{m:+g} N m{sense[m > 0]}" for m in moments]] + rows if rows else []


def _bundle_lines(s: dict) -> list[str]:
    """Summary entries that map bundles to a number (``..._mm``, ``..._percent``): one line
    each."""
    units = {"_mm": "mm", "_percent": "%", "_deg": "deg"}
    out = []
    for key, value in s.items():
        if isinstance(value, dict) and value and all(
                isinstance(v, int | float) and not isinstance(v, bool) for v in value.values()):
            unit = next((u for suffix, u in units.items() if key.endswith(suffix)), "")
            if not unit:
                continue
            quantity = key.removesuffix(next(x for x in units if key.endswith(x)))
            out.append(f"- `{quantity}`: " + ", ".join(
                f"{k} {_value(v, unit)}" for k, v in value.items()))
    return out


def render_elbow_validation(summary: dict[str, dict]) -> str:
    """Every metric of the experiments other than the hand moment arms (value, band, verdict),
    the load-displacement angles, and the per-bundle ligament numbers."""
    rows = []
    for name, entry in summary.items():
        if name == "hand-moment-arms":
            continue
        if entry.get("status") == "failed":
            rows.append([f"`{name}`", "**failed**", _last_line(entry), "", ""])
            continue
        for k, m in enumerate(_field(entry, "metrics", f"summary.json {name}")):
            rows.append([f"`{name}`" if k == 0 else "", m["name"],
                         _value(m["value"], m["unit"]), _band(m), _verdict(m)])
    lines = _table(["experiment", "metric", "model", "band", "inside"], rows)
    if "elbow-load-displacement" in summary:
        s = _field(summary["elbow-load-displacement"], "summary",
                   "summary.json elbow-load-displacement")
        ld = _load_displacement_rows(s)
        if ld:
            lines += ["", "Change of the varus/valgus angle under the load-displacement moments "
                      "(muscles off; `elbow-load-displacement`):", ""]
            lines += _table(["state", "flexion", *ld[0]], ld[1:])
    for name in ("ligament-elongation",):
        if name in summary and summary[name].get("status") != "failed":
            bundles = _bundle_lines(_field(summary[name], "summary", f"summary.json {name}"))
            if bundles:
                lines += ["", f"Per bundle (`{name}`):", "", *bundles]
    return "\n".join(lines)


# --------------------------------------------------------------------------- benchmarks


def _result_file(path: Path, run: str) -> dict:
    """A committed result (JSON) with ``_where`` set; ``ValueError`` saying how to make it."""
    try:
        record = json.loads(path.read_text())
    except FileNotFoundError:
        raise ValueError(f"{path}: no such result; run `{run}`") from None
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not valid JSON ({exc})") from None
    record["_where"] = str(path)
    return record


def bench_record(name: str, results_dir: str | Path | None = None) -> dict:
    """``benchmarks/results/<name>.json`` (or in ``results_dir``), checked for the common
    fields; ``ValueError`` naming the file when it is missing or not a benchmark record."""
    path = Path(results_dir or RESULTS_DIR) / f"{name}.json"
    run = ("python -m hand_elbow.tools.fuzz --per-format 10000 --out "
           "benchmarks/results/fuzz.json") if name == "fuzz" else f"hand-elbow bench {name}"
    record = _result_file(path, run)
    for key in ("benchmark", "schema", "date", "command", "machine", "parameters", "results"):
        _field(record, key, str(path))
    if record["benchmark"] != name or record["schema"] != BENCH_SCHEMA:
        raise ValueError(f"{path}: benchmark {record['benchmark']!r} schema {record['schema']}"
                         f"; expected {name!r} schema {BENCH_SCHEMA}")
    return record


def _machine(record: dict) -> str:
    m, where = record["machine"], record["_where"]
    threads = m.get("blas_threads")
    blas = f" (BLAS limited to {_plural(threads, 'thread')})" if threads else ""
    return (f"{_field(m, 'cpu', where)}, {_field(m, 'cores', where)} cores{blas}, "
            f"{_field(m, 'os', where)}, Python {_field(m, 'python', where)}, "
            f"MuJoCo {_field(m, 'mujoco', where)}, numpy {_field(m, 'numpy', where)}")


def _heading(record: dict, what: str) -> str:
    return (f"`{record['command']}` ({_machine(record)}; {record['date'][:10]}): {what}")


def _config_name(name: str) -> str:
    return name.upper().replace("_", "-")


def render_build(record: dict) -> str:
    where = record["_where"]
    builds = _field(record, "results.builds", where)
    subjects = list(dict.fromkeys(b["subject"] for b in builds))
    configs = list(dict.fromkeys(b["config"] for b in builds))
    seconds = {(b["subject"], b["config"]): b["seconds"] for b in builds}
    info = _field(record, "results.subjects", where)

    def who(label: str) -> str:
        s = info.get(label, {})
        return (f"{label} ({s.get('side', '?')}, {s.get('height_m', '?')} m, "
                f"{s.get('mass_kg', '?')} kg)")

    def cell(subject: str, config: str) -> str:
        t = sorted(seconds.get((subject, config), []))
        if not t:
            return "-"
        median = statistics.median(t)
        spread = f" ({_num(t[0] * 1e3)}-{_num(t[-1] * 1e3)})" if len(t) > 1 else ""
        return f"{_num(median * 1e3)} ms{spread}"

    n = sorted({len(v) for v in seconds.values()})
    head = _heading(record, "time to scale the anatomy, build and compile the model, median "
                    f"of {'/'.join(map(str, n))} build{'s' if n != [1] else ''} per subject "
                    "and configuration" + (" (fastest-slowest)" if n != [1] else "") + ":")
    rows = [[_config_name(c), *(cell(s, c) for s in subjects)] for c in configs]
    return "\n".join([head, "", *_table(["configuration", *map(who, subjects)], rows)])


def render_recruitment(record: dict) -> str:
    where = record["_where"]
    r = _field(record, "results", where)
    model, runs = _field(r, "model", where), _field(r, "runs", where)
    default = _field(r, "default_solver", where)
    p = record["parameters"]
    n_runs = len(runs)
    entries: dict[tuple[str, str], list[dict]] = {}
    for run in runs:
        for e in _field(run, "recruitment", where):
            entries.setdefault((e["solver"], e["criterion"]), []).append(e)
    solvers = list(dict.fromkeys(s for s, _ in entries))
    criteria = list(dict.fromkeys(c for _, c in entries))

    def cell(solver: str, criterion: str) -> str:
        es = entries.get((solver, criterion), [])
        if not es:
            return "-"
        text = _span(e["frames_per_s"] for e in es)
        own = [e["answered_by_solver"] for e in es]
        failed = [e["failed"] for e in es]
        if min(own) < es[0]["frames"]:
            text += (f"; {_span(own)} of {es[0]['frames']} frames answered by {solver}, the "
                     "others by its fallback")
        if max(failed):
            text += f"; {_span(failed)} failed"
        return text

    rows = [[f"{s} (default)" if s == default else s, *(cell(s, c) for c in criteria)]
            for s in solvers]
    slsqp = [_field(run, "slsqp", where) for run in runs]
    rows.append([f"scipy SLSQP (baseline, forces as variables; "
                 f"{_plural(slsqp[0]['frames'], 'frame')})",
                 _span(x["frames_per_s"] for x in slsqp), *([""] * (len(criteria) - 1))])
    runs_text = "one run" if n_runs == 1 else f"the range of {n_runs} runs"
    head = _heading(record, f"frames/s of inverse dynamics + recruitment on "
                    f"{_config_name(model['config'])} ({model['muscles']} muscle elements, "
                    f"{model['dofs']} DOFs), {p.get('n_frames')} frames of a smooth synthetic "
                    "motion of every DOF sampled at 100 Hz, each solver through the frames in "
                    f"order; {runs_text}:")
    power = r.get("polynomial_power")
    header = [f"{c} p = {power:g}" if c == "polynomial" and power else c for c in criteria]
    lines = [head, "", *_table(["solver", *header], rows)]
    replay = [_field(run, "replay", where)["frames_per_s"] for run in runs]
    best = [max(e["frames_per_s"] for e in _field(run, "recruitment", where)
                if e["solver"] == default and e["criterion"] == "quadratic") for run in runs]
    ratio = [b / s["frames_per_s"] for b, s in zip(best, slsqp, strict=True)]
    lines += ["", f"`he.replay` (inverse dynamics, {default} quadratic and joint reactions) "
              f"runs at {_span(replay)} frames/s in the same run{'s' if n_runs > 1 else ''}; "
              f"{default} quadratic is {_span(ratio, 2)} times faster than SLSQP."]
    opensim = [run.get("opensim") for run in runs]
    if any(opensim):
        done = [o for o in opensim if o]
        lines += ["", f"OpenSim {done[0]['version']} static optimization on the comparable "
                  f"model (`hand_elbow.tools.opensim_comparison`, {done[0]['frames']} frames, "
                  f"{_span(o['solved'] for o in done)} solved): "
                  f"{_span(o['frames_per_s'] for o in done)} frames/s."]
    else:
        lines += ["", "OpenSim static optimization was not timed in this run (`opensim` not "
                  "installed; where it is, the same command times it)."]
    return "\n".join(lines)


def render_elbow(record: dict) -> str:
    where = record["_where"]
    sweeps = _field(record, "results.sweeps", where)
    lo, hi = _field(record, "results.valgus_range_deg", where)
    n = sweeps[0]["moments"]
    flexions = sorted({s["flexion_deg"] for s in sweeps})
    injuries = list(dict.fromkeys(s["injury"] for s in sweeps))
    total = sum(s["seconds"] for s in sweeps)
    unsolved = sum(s["unsolved"] for s in sweeps)
    return _heading(record, (
        f"one sweep of {n} varus/valgus moments (-6 to 6 N m) at one flexion angle, muscles "
        f"recruited at every step, takes {_span([s['seconds'] for s in sweeps], 2)} s for the "
        f"intact elbow and each of the {len(injuries) - 1} injury scenarios at "
        f"{'/'.join(f'{f:g}' for f in flexions)} deg; all {len(sweeps) * n:,} solves take "
        f"{_num(total)} s, and {unsolved:,} of them have no equilibrium within the "
        f"varus/valgus range ({_num(lo)} to {_num(hi)} deg)."))


def render_pipeline(record: dict) -> str:
    """The pipeline benchmark: per case (``results.cases``; a record of one case without
    ``cases`` is the bundled C3D) its frames, markers, the best run's seconds per step and
    the frames per second end to end."""
    where = record["_where"]
    r = _field(record, "results", where)
    cases = r["cases"] if "cases" in r else [{**r, "name": "bundled C3D"}]
    parts = []
    for case in cases:
        runs = _field(case, "runs", where)
        best = min(runs, key=lambda run: run["total"])
        steps = ", ".join(f"{k} {_num(v, 2)} s" for k, v in best.items() if k != "total")
        rates = _span(case["frames"] / run["total"] for run in runs)
        rate = f" at {_num(case['rate_hz'])} Hz" if "rate_hz" in case else ""
        accuracy = ""
        if "median_marker_rms_mm" in case:
            accuracy = f"; median marker RMS {_num(case['median_marker_rms_mm'], 2)} mm"
        if "angle_rms_deg" in case:
            accuracy += f", joint angles {_num(case['angle_rms_deg'], 2)} deg RMS from the truth"
        parts.append(
            f"{case['name']}, {case['frames']:,} frames{rate} with {case['markers']} markers, "
            f"best of {_plural(len(runs), 'run')}: {steps}, total {_num(best['total'], 2)} s: "
            f"**{_num(case['frames'] / best['total'])} frames/s end to end** (all runs: "
            f"{rates} frames/s){accuracy}.")
    return _heading(record, "the whole pipeline (read, marker placement, IK, ID + "
                    "recruitment + reactions, write), one core: " + " ".join(parts))


def render_envs(record: dict) -> str:
    where = record["_where"]
    r = _field(record, "results", where)
    runs, dt = _field(r, "runs", where), float(_field(r, "timestep_s", where))
    k = _field(r, "physics_steps_per_env_step", where)
    tasks = list(dict.fromkeys(t for run in runs for t in run["environment_steps_per_s"]))
    rates = "; ".join(f"{t} {_span(run['environment_steps_per_s'][t] for run in runs)}"
                      for t in tasks)
    raw = [run["mj_step_per_s"] for run in runs]
    return _heading(record, (
        f"zero policy, {k} physics step{'s' if k != 1 else ''} of {_num(dt * 1e3)} ms per "
        f"environment step, {len(runs)} run{'s' if len(runs) != 1 else ''} of "
        f"{_num(record['parameters'].get('steps', 0))} steps: environment steps/s {rates}; raw "
        f"`mj_step` of the same model {_span(raw)} steps/s ({_span([x * dt for x in raw], 2)} "
        "times real time)."))


# --------------------------------------------------------------------------- references


def references(path: str | Path | None = None) -> list[dict[str, str]]:
    """The rows of ``datasets/references.csv``; ``ValueError`` naming the file and line for a
    row without authors, year or title."""
    path = Path(path or REFERENCES)
    with path.open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    for i, row in enumerate(rows, start=2):
        for key in ("authors", "year", "title"):
            if not (row.get(key) or "").strip():
                raise ValueError(f"{path} line {i}: empty {key!r} (every reference needs "
                                 "authors, year and title)")
    return rows


def _sentence(text: str) -> str:
    text = text.strip()
    return text if text.endswith((".", "?", "!")) else text + "."


def render_references(rows: list[dict[str, str]]) -> str:
    """``authors (year). title. journal. doi:... PMID ... <url>`` per reference, sorted by
    authors and year; ``[unverified]`` where the row's note starts so."""
    out = []
    for row in sorted(rows, key=lambda r: (r["authors"].lower(), r["year"])):
        def get(key: str, row: dict[str, str] = row) -> str:
            return (row.get(key) or "").strip()

        text = f"- {get('authors')} ({get('year')}). {_sentence(get('title'))}"
        if get("journal"):
            text += f" {_sentence(get('journal'))}"
        ids = ([f"doi:{get('doi')}"] if get("doi") else []) + \
            ([f"PMID {get('pmid')}"] if get("pmid") else []) + \
            ([f"<{get('url')}>"] if get("url") else [])
        if ids:
            text += " " + ", ".join(ids) + "."
        if get("note").lower().startswith("unverified"):
            text += " [unverified]"
        out.append(text)
    return "\n".join(out)


# --------------------------------------------------------------------------- rendering


def render_fuzz(record: dict) -> str:
    """The fuzz counts per format (``python -m hand_elbow.tools.fuzz``)."""
    where = record["_where"]
    results = _field(record, "results", where)
    rows = [[f"`{name}`", _num(int(r["inputs"])), _num(int(r["typed"])), _num(int(r["ok"])),
             _num(int(r["other"])), _num(int(r["crash"])), _num(int(r["hang"]))]
            for name, r in results.items()]
    total = sum(int(r["inputs"]) for r in results.values())
    bad = sum(int(r["other"]) + int(r["crash"]) + int(r["hang"]) for r in results.values())
    lines = [_heading(record, (
        f"{_num(total)} malformed inputs over {len(results)} readers, each read in a worker "
        f"process: **{_num(bad)} other exceptions, crashes or hangs**.")), ""]
    return "\n".join(lines + _table(["reader", "inputs", "refused (typed error)", "read",
                                     "other exception", "crash", "hang"], rows))


REAL_RECORDINGS = ("default", "girdle", "leap")  # benchmarks/results/real_recording/<name>/


def render_real_recordings(results_dir: str | Path | None = None) -> str:
    """The replay's accuracy on the public recordings (``benchmarks/real_recording.py``, one
    summary per run in ``benchmarks/results/real_recording/<run>/``)."""
    base = Path(results_dir or RESULTS_DIR) / "real_recording"
    rows = []
    for run in REAL_RECORDINGS:
        path = base / run / "real_recording_summary.json"
        s = _result_file(path, f"python benchmarks/real_recording.py ... --out {path.parent}")
        where = str(path)
        med = _field(s, "heldout_median_rms_mm", where)
        targets = _field(s, "targets", where)

        def mm(key: str, med: dict = med) -> str:
            v = med.get(key)
            return "-" if v is None or v != v else _num(float(v), 2)

        held = [k for k, t in targets.items() if t["holds"]]
        worst = {k: t for k, t in targets.items() if k.startswith("worst_")}

        def floor(target: dict) -> str:
            v = target.get("rigid_floor_mm")
            return "-" if v is None or v != v else _num(float(v), 2)

        shoulder = s.get("model_config", {}).get("shoulder", "fixed")
        rows.append([f"`{Path(s['file']).name}`", str(shoulder),
                     f"{s['markers_used']} of {s['markers_recorded']}",
                     f"{_field(s, 'calibration', where)['heldout_frames']}",
                     mm("all"), mm("trunk"), mm("arm"), mm("hand"),
                     " / ".join(_num(float(t["value"]), 2) if isinstance(t["value"], float)
                                else "-" for t in worst.values()),
                     " / ".join(floor(t) for k, t in targets.items() if k != "trunk_tracked"),
                     f"{len(held)} of {len(targets)}",
                     _num(float(s["frames_per_s"]))])
    return "\n".join(_table(
        ["recording", "shoulder", "markers used", "held-out frames", "median RMS (mm)",
         "trunk", "arm", "hand", "worst arm / hand marker RMS (mm)",
         "rigid floor: median / worst arm / worst hand (mm)", "targets holding",
         "frames/s"], rows))


def render_postures(record: dict) -> str:
    """The static-postures check and the motions' reserves (``hand-elbow bench postures``)."""
    where = record["_where"]
    r = _field(record, "results", where)
    n, bad = int(_field(r, "postures", where)), int(_field(r, "postures_with_reserves", where))
    dofs = _field(r, "reserve_dofs", where)
    top = ", ".join(f"{d} {c}" for d, c in list(dofs.items())[:4])
    motions = _field(r, "motions", where)
    moving = "; ".join(
        f"{name}: {m['frames_with_reserves']} of {m['frames']} frames"
        + (f" (largest {_num(m['largest_reserve_nm'] * 1e3, 2)} mN m)"
           if m["frames_with_reserves"] else "")
        for name, m in motions.items())
    return _heading(record, (
        f"of {n} random gravity-only static postures (every hand, wrist and forearm DOF in the "
        f"middle 60 % of its range, the elbow 20-120 deg), **{n - bad} ({_num(100 * (n - bad) / n)}"
        f" %) need no reserve above 1e-3 N m**"
        + (f"; the {bad} that do need at most {_num(r['largest_reserve_nm'] * 1e3, 2)} mN m "
           f"(postures per DOF: {top})" if bad else "")
        + f". Largest passive force in those postures {_num(r['largest_passive_n'], 3)} N "
        f"({r['largest_passive_element']}), largest web-skin force "
        f"{_num(r['largest_web_skin_n'], 3)} N against the bound of "
        f"{_num(r['web_skin_bound_n'], 3)} N."
        + (f" Frames with reserves above 1e-3 N m in motions: {moving}." if motions else "")))


STUDIES_DIR = "studies"  # benchmarks/results/studies/<study>/summary.json: committed study runs


def study_summary(name: str, results_dir: str | Path | None = None) -> dict:
    """The committed run of study ``name`` (``benchmarks/results/studies/<name>/
    summary.json``, written by ``hand-elbow study <name> --out`` that folder)."""
    path = Path(results_dir or RESULTS_DIR) / STUDIES_DIR / name / "summary.json"
    return _result_file(path, f"hand-elbow study {name} ... --out DIR; "
                              f"cp DIR/summary.json {path}")


def render_replay(record: dict) -> str:
    """``he.replay``'s frames per second and its stages (``hand-elbow bench replay``)."""
    where = record["_where"]
    best = _field(record, "results.best.frames_per_s", where)
    p = record["parameters"]
    stages = [("inverse dynamics", "stage_inverse_dynamics"), ("recruitment", "stage_recruitment"),
              ("joint reactions", "stage_reactions"), ("bookkeeping", "stage_bookkeeping")]
    rows = [["`he.replay` (ID + recruitment + reactions)", _num(float(best["replay"]), 3),
             _num(1e6 / float(best["replay"]), 3)],
            *([name, _num(float(best[key]), 3), _num(1e6 / float(best[key]), 3)]
              for name, key in stages),
            ["ID + recruitment alone", _num(float(best["id_recruitment"]), 3),
             _num(1e6 / float(best["id_recruitment"]), 3)],
            ["reactions the straightforward way (one `mj_rnePostConstraint` with the wrenches)",
             _num(float(best["reactions_straightforward"]), 3),
             _num(1e6 / float(best["reactions_straightforward"]), 3)]]
    writers = ", ".join(f"{k.removeprefix('write')} {_num(float(v), 3)}"
                        for k, v in best.items() if k.startswith("write"))
    return "\n".join([_heading(record, (
        f"the first {p['frames']} frames of `task{p['task']}.mot`, WRAP-SINGLE, "
        f"{p['criterion']}, {p['solver'].upper()}, best of {p['repeat']} runs:")), "",
        *_table(["stage", "frames/s", "us per frame"], rows), "",
        f"Writing the results (frames/s): {writers}."])


def render_trial_recruitment(results_dir: str | Path | None = None) -> str:
    """Whole-trial recruitment against frame-wise (``benchmarks/trial_recruitment.py``, its
    ``trial_recruitment.json`` in ``benchmarks/results/trial_recruitment/``)."""
    path = Path(results_dir or RESULTS_DIR) / "trial_recruitment" / "trial_recruitment.json"
    record = _result_file(path, f"python benchmarks/trial_recruitment.py --out {path.parent} "
                                "--frames 50 200 1000 --window 50 --osqp-frames 200 --repeat 3")

    def cell(run: dict | None) -> str:
        if not run:
            return "-"
        return (f"{_num(float(run['frames_per_s']), 2)} ({run['answered_by']}, "
                f"{run['solver_iterations']:,} iterations)")

    rows = []
    runs = _field(record, "speed", str(path))
    for run in runs:
        windows = run.get("trial_windows")
        excess = ""
        if windows and windows.get("objective") and run["trial"].get("objective"):
            whole = float(run["trial"]["objective"])
            excess = (f", criterion {(float(windows['objective']) - whole) / whole:+.1e} "
                      "relative to one QP")
        rows.append([f"{run['frames']:,}", _num(float(run["framewise_daqp"]["frames_per_s"]), 3),
                     cell(run["trial"]),
                     cell(windows) + (f", windows of {windows['window_frames']}{excess}"
                                      if windows else ""),
                     cell(run.get("trial_osqp"))])
    repeat = runs[0].get("repeat", 1) if runs else 1
    e = _field(record, "effect", str(path))
    shifts = [(c, abs(x)) for c, ch in e["channels"].items()
              for x in (*ch["onset_shift_s"], *ch["offset_shift_s"]) if x is not None]
    worst = max(shifts, key=lambda cx: cx[1]) if shifts else None
    return "\n".join([
        f"`{record['command']}` ({_machine(record)}; {record['date'][:10]}): ID + recruitment, "
        f"frames/s (best of {repeat} runs, one BLAS thread), on the recruitment benchmark's "
        f"smooth motion (WRAP-SINGLE, quadratic); in brackets the solver that answered and its "
        f"own iterations (Newton steps, or OSQP's ADMM iterations):", "",
        *_table(["frames", "frame-wise DAQP", "trial horizon, banded", "trial horizon, banded "
                 "in windows", "trial horizon, OSQP"], rows), "",
        f"On `task{e['task']}.mot` (frames {e['start_frame']}-{e['start_frame'] + e['frames'] - 1},"
        f" {_num(float(e['rate_hz']), 3)} Hz, time constants "
        f"{' / '.join(_num(1e3 * float(t), 2) for t in e['activation_time_constants_s'])} ms): "
        f"the largest frame-to-frame activation change is "
        f"{_num(float(e['frame']['largest_jump']), 2)} frame-wise "
        f"({e['frame']['largest_jump_muscle']}) and {_num(float(e['trial']['largest_jump']), 2)}"
        f" with the trial horizon ({e['trial']['largest_jump_muscle']}); the EMG channels' "
        f"detected on-sets move by {_num(1e3 * float(e['onset_shift_mean_abs_s']), 2)} ms and "
        f"off-sets by {_num(1e3 * float(e['offset_shift_mean_abs_s']), 2)} ms on average"
        + (f" (at most {_num(1e3 * worst[1], 2)} ms, {worst[0]})" if worst else "")
        + " (figure: `benchmarks/results/trial_recruitment/trial_recruitment.png`)."])


def render_study_engine(record: dict) -> str:
    """The study engine's own cost (``hand-elbow bench studies``)."""
    where = record["_where"]
    r = _field(record, "results", where)
    names = {"in_process": "in-process loop", "pool_2": "process pool, 2 workers",
             "dask_local_2": "Dask LocalCluster, 2 workers"}
    rows = [[names.get(k, k), _num(float(e["tasks_per_s"]), 3), _num(float(e["startup_s"]), 2),
             "yes" if e["results_equal_in_process"] else "no"]
            for k, e in _field(r, "executors", where).items()]
    store = _field(r, "store", where)
    return "\n".join([_heading(record, (
        f"{r['n_tasks']:,} tasks of {_num(float(r['task_own_ms']), 2)} ms each; a resume of "
        f"the finished folder {_num(float(r['resume_all_skipped_s']) * 1e3, 2)} ms; the "
        f"store {_num(float(store['bytes_per_task']), 3)} bytes a task, read back in "
        f"{_num(float(store['read_s']) * 1e3, 2)} ms.")), "",
        *_table(["executor", "tasks/s", "start-up (s)", "results equal the loop's"], rows)])


def render_sensitivity(record: dict, results_dir: str | Path | None = None) -> str:
    """The sensitivity study: its committed 1,000-sample run (``benchmarks/results/studies/
    sensitivity/summary.json``: elapsed time, CV of the reactions) and the per-task cost
    (``hand-elbow bench sensitivity``)."""
    where = record["_where"]
    r = _field(record, "results", where)
    run = study_summary("sensitivity", results_dir)
    trials = _field(run, "trials", run["_where"])
    per_task = _field(r, "per_task_s", where)
    perturb = _field(r, "perturb_s", where)

    def ms(v: float) -> str:
        return _num(float(v) * 1e3, 2)

    costs = "; ".join(
        f"{t}: replay {_num(float(c['replay']), 2)} s, outputs {_num(float(c['outputs']), 2)} s,"
        f" store {ms(c['write'])} ms" for t, c in per_task.items())
    head = _heading(record, (
        f"applying a sample by editing the compiled model {ms(perturb['in_place_edit'])} ms "
        f"(a rebuild from a perturbed spec {ms(perturb['rebuild_from_spec'])} ms, an edited "
        f"and recompiled MjSpec {ms(perturb['mjspec_edit_recompile'])} ms); per task "
        f"({r['criterion']} criterion) {costs}."))
    samples = int(_field(run, "samples", run["_where"]))
    failed = int(run["failed"]["count"])
    lines = [head, "", (
        f"The committed run, `hand-elbow study sensitivity --samples {samples:,} --workers 2 "
        f"--out DIR` (its `summary.json` is `benchmarks/results/studies/sensitivity/"
        f"summary.json`; {run['criterion']} criterion, seed "
        f"{run['seed']}, {run['parameters']} parameters): **{_num(float(run['elapsed_s']) / 60, 2)}"
        f" min** for {samples:,} samples x {len(trials)} trials on the same machine, "
        f"{failed} task(s) failed. Joint reaction forces averaged over the standard model's "
        f"active periods, % body weight: the standard model, and mean +- SD (CV) over the "
        f"samples:"), ""]
    joints = ("wrist", "cmc1", "cmc2", "cmc5", "mcp1", "mcp2", "mcp5")
    rows = []
    for t, d in trials.items():
        out = d["outputs"]
        rows.append([t, *(f"{_num(float(out['reaction_' + j]['standard']), 2)}; "
                          f"{_num(float(out['reaction_' + j]['mean']), 2)} +- "
                          f"{_num(float(out['reaction_' + j]['sd']), 2)} "
                          f"({_num(100 * float(out['reaction_' + j]['cv']), 2)} %)"
                          for j in joints)])
    lines += _table(["trial", *joints], rows)
    return "\n".join(lines)


def render_elbow_stability(record: dict) -> str:
    """The elbow-stability study (``hand-elbow bench elbow-stability``): its wall time, a
    resumed rerun, and each scenario's average stability contribution."""
    from hand_elbow.model.injury import Injury

    where = record["_where"]
    r = _field(record, "results", where)
    head = _heading(record, (
        f"the whole study, {int(r['solves']):,} equilibria on {r['workers']} worker processes "
        f"into a fresh folder, **{_num(float(r['seconds']), 2)} s**; a rerun on the same folder "
        f"(nothing left to compute) {_num(float(r['rerun_seconds']), 2)} s, its summary "
        + ("identical" if r["rerun_summary_identical"] else "DIFFERENT")
        + f"; {int(r['no_equilibrium'])} moments without an equilibrium within the valgus "
        "range (reported, not extrapolated)."))
    rows = [[n, Injury.scenario(int(n)).label.split(": ", 1)[-1], _num(float(v), 3)]
            for n, v in sorted(_field(r, "average_contribution_percent", where).items(),
                               key=lambda kv: int(kv[0]))]
    return "\n".join([head, "", *_table(["scenario", "injury", "average contribution (%)"],
                                         rows)])


def render_perineal(results_dir: str | Path | None = None) -> str:
    """The perineal-protection study on the bundled synthetic trial (``benchmarks/results/
    studies/perineal-protection/summary.json``)."""
    run = study_summary("perineal-protection", results_dir)
    where = run["_where"]
    variants = _field(run, "variants", where)
    joints = list(_field(variants, "detailed_free", where)["loads"])
    rows = []
    for j in joints:
        cells = [j]
        for v in ("detailed_free", "detailed_thigh", "reduced_free"):
            load = variants[v]["loads"][j]
            cells.append(f"{_num(float(load['peak_percent_body_weight']), 3)} "
                         f"({_num(float(load['mean_percent_body_weight']), 3)})")
        c = run["comparisons"]["reduced_vs_detailed_free"][j]
        cells.append(f"{float(c['peak_change_percent']):+.1f} / "
                     f"{float(c['mean_change_percent']):+.1f}")
        rows.append(cells)
    reserves = "; ".join(
        f"{v.replace('_', ', ')}: {d['frames_with_reserves']} of {d['frames']} frames (largest "
        f"{_num(float(d['largest_reserve']['reserve_nm']), 2)} N m at "
        f"{d['largest_reserve']['dof']})" for v, d in variants.items()
        if d["frames_with_reserves"])
    spring = run["thigh_spring"]
    return "\n".join([
        f"`hand-elbow study perineal-protection --out DIR` (its `summary.json` is "
        f"`benchmarks/results/studies/perineal-protection/summary.json`; the bundled synthetic "
        f"trial: {run['frames']} frames, "
        f"{_num(float(run['duration_s']), 2)} s; body weight {_num(float(run['body_weight_n']), 3)}"
        f" N; thigh spring k = {_num(float(spring['stiffness_n_per_m']), 3)} N/m): peak (mean) "
        f"joint force, % body weight, and the reduced hand's change against the detailed "
        f"hand's, arm free:", "",
        *_table(["joint", "detailed, arm free", "detailed, elbow on the thigh",
                 "reduced hand, arm free", "reduced vs detailed: peak / mean (%)"], rows), "",
        f"Frames that needed reserve torques: {reserves or 'none'}."])


BENCH_BLOCKS: dict[str, tuple[str, Callable[[dict], str]]] = {
    "performance-build": ("build", render_build),
    "performance-recruitment": ("recruitment", render_recruitment),
    "performance-elbow": ("elbow", render_elbow),
    "performance-pipeline": ("pipeline", render_pipeline),
    "performance-envs": ("envs", render_envs),
    "static-postures": ("postures", render_postures),
    "fuzz": ("fuzz", render_fuzz),
    "performance-replay": ("replay", render_replay),
    "performance-studies": ("studies", render_study_engine),
    "study-elbow-stability": ("elbow-stability", render_elbow_stability),
}
VALIDATION_BLOCKS: dict[str, Callable[[dict], str]] = {
    "validation": render_validation,
    "hand-moment-arms": render_hand_moment_arms,
    "elbow-validation": render_elbow_validation,
}
BLOCKS = (*VALIDATION_BLOCKS, *BENCH_BLOCKS, "trial-recruitment", "study-sensitivity",
          "study-perineal", "real-recordings", "references")


def render(names: Iterable[str], summary: str | Path | dict | None = None,
           results_dir: str | Path | None = None,
           references_csv: str | Path | None = None) -> dict[str, str]:
    """The content of each block in ``names``. ``summary``: a validation summary (dict or
    ``summary.json``; default: run the validation, only if a validation block is asked for);
    ``results_dir``: the benchmark results (default ``benchmarks/results``)."""
    names = list(names)
    unknown = [n for n in names if n not in BLOCKS]
    if unknown:
        raise ValueError(f"unknown generated block(s) {', '.join(unknown)}; known: "
                         + ", ".join(BLOCKS))
    out = {}
    if any(n in VALIDATION_BLOCKS for n in names):
        data = summary if isinstance(summary, dict) else validation_summary(summary)
        for n in names:
            if n in VALIDATION_BLOCKS:
                out[n] = VALIDATION_BLOCKS[n](data)
    for n in names:
        if n in BENCH_BLOCKS:
            bench, draw = BENCH_BLOCKS[n]
            out[n] = draw(bench_record(bench, results_dir))
        elif n == "references":
            out[n] = render_references(references(references_csv))
        elif n == "real-recordings":
            out[n] = render_real_recordings(results_dir)
        elif n == "study-sensitivity":
            out[n] = render_sensitivity(bench_record("sensitivity", results_dir), results_dir)
        elif n == "study-perineal":
            out[n] = render_perineal(results_dir)
        elif n == "trial-recruitment":
            out[n] = render_trial_recruitment(results_dir)
    return out


def replace_blocks(text: str, rendered: dict[str, str], where: str = "README"
                   ) -> tuple[str, list[str]]:
    """``text`` with the content of each block in ``rendered`` replaced; and the names of the
    blocks whose content changed."""
    lines = text.split("\n")
    spans = blocks(text, where)
    changed = []
    for name, (start, stop) in sorted(spans.items(), key=lambda kv: -kv[1][0]):
        if name not in rendered:
            continue
        # a blank line on either side, so that the markers never join a table or paragraph
        new = ["", *rendered[name].strip("\n").split("\n"), ""]
        if lines[start:stop] != new:
            changed.append(name)
            lines[start:stop] = new
    return "\n".join(lines), sorted(changed)


def update(readme: str | Path | None = None, check: bool = False,
           summary: str | Path | dict | None = None, results_dir: str | Path | None = None,
           references_csv: str | Path | None = None) -> tuple[list[str], list[str]]:
    """Render every generated block of ``readme`` (default the repository's README.md) and,
    unless ``check``, write the README back (atomically) when a block changed. Returns (the
    blocks that are stale or were rewritten, the known blocks the README lacks: the
    references block counts only where ``datasets/references.csv`` exists)."""
    path = Path(readme or README)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise ValueError(f"{path}: no such README (hand-elbow readme runs in a clone of the "
                         "repository, or give --readme FILE)") from None
    present = list(blocks(text, str(path)))
    rendered = render(present, summary, results_dir, references_csv)
    new, changed = replace_blocks(text, rendered, str(path))
    if changed and not check:
        write_text(path, new)
    refs = Path(references_csv or REFERENCES)
    expected = [b for b in BLOCKS if b != "references" or refs.is_file()]
    return changed, [b for b in expected if b not in present]
