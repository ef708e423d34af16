"""The sensitivity of the hand to anatomical uncertainty: a Latin-hypercube study of the PCSA and
attachment sites of every hand and wrist muscle (``hand-elbow study sensitivity``).

Design (after the sensitivity study of Melzner 2022, doctoral thesis):

- Inputs: ``hand_elbow.studies.perturbation.parameters`` (PCSA and the origin/insertion sites
  of the muscles of ``datasets/muscles_havelkova2020.csv``, Havelkova et al. 2020; normal,
  truncated at +-3 SD). ``sample_matrix``: a Latin hypercube (Helton & Davis 2003) of
  ``scipy.stats.qmc.LatinHypercube(d, seed=seed)`` in the unit cube, mapped through each
  parameter's truncated-normal inverse CDF (``scipy.stats.truncnorm.ppf``): the same seed
  gives the same matrix bit for bit. It is the study's ``arrays["samples"]`` (n_samples x
  n_parameters, PCSA mm^2 and site displacements mm).
- Trials (``TRIALS``): the three tasks of the original study, the bundled joint-angle motions
  of ``datasets/examples`` (``hand_elbow.tools.examples``; tasks of ``datasets/emg_tasks.csv``):
  ``finger_abduction`` (task 1, ab-/adduction of all fingers), ``thumb_flexion`` (task 5),
  ``thumb_abduction`` (task 4); five repetitions each, replayed without inverse kinematics at
  the EMG validation's 40 frames/s (``hand_elbow.validation.emg.MODEL_RATE_HZ``, the motion
  resampled as ``run_emg`` does), simple muscles, with the package's default criterion,
  quadratic (``--criterion polynomial``: the EMG validation's power 5, 2.3-2.7 s instead of
  0.16-0.4 s per 400-frame replay on a 2-core Xeon, since each frame's QP is solved 12 times
  (median) in the sequential iteration; 1,000 samples then take about an hour on 2 cores, not
  15 minutes; ``hand-elbow bench sensitivity --criterion polynomial`` measures it).
  ``--horizon trial`` recruits each trial as one QP with first-order activation dynamics
  (``he.Recruitment(horizon="trial")``), so the on-/off-sets follow activations that cannot
  jump between frames.
- Tasks: one per sample and trial (``s0042/thumb_flexion``), plus the unperturbed standard
  model of each trial (``standard/<trial>``). A sample is applied to one compiled model per
  worker process by editing its site positions and strengths
  (``perturbation.Perturbation``, exact for simple muscles and about 200 times cheaper than a
  rebuild: ``benchmarks/sensitivity.py``).
- Outputs per task (``evaluate``): per EMG channel the model envelope
  (``validation.emg.model_envelopes``: the maximum activation over the channel's muscles) as
  an array, its mean over the standard model's active periods and its maximum, its active
  periods (``validation.emg.detect_onsets`` with the model's minimum level, as ``compare``
  does for the model's signal), the on-/off-set differences from the standard model's
  periods (``validation.emg.onset_differences``, NaN for a standard period without a match);
  the joint reaction force magnitudes at the wrist, CMC1-5 and MCP1-5 in % body weight,
  averaged over the standard model's active periods (the union of the periods of all its
  channels in that trial); frames not solved and the largest reserve.
- Summary (``summarize``, a pure function of the results): per output the mean, SD (n - 1) and
  CV over the samples and the standard model's value; r(eps) curves (Rebba & Mahadevan 2008,
  ``hand_elbow.studies.reliability``) of the reactions relative to the standard model and of
  the on-/off-set differences; the failed tasks with their messages.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import warnings
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

import hand_elbow as he
from hand_elbow import datasets
from hand_elbow.formats.atomic import save_png, write_text
from hand_elbow.model.config import ModelConfig
from hand_elbow.results import ReservesWarning
from hand_elbow.studies import perturbation, reliability
from hand_elbow.studies.engine import Study, StudyRun, Task, cached, run_study, spec_arrays
from hand_elbow.validation.emg import comparison
from hand_elbow.validation.emg.agreement import onset_differences
from hand_elbow.validation.emg.onsets import active_mask, detect_onsets

NAME = "sensitivity"
# trial -> the bundled example task (datasets/examples/task<n>.mot, datasets/emg_tasks.csv)
TRIALS = {"finger_abduction": 1, "thumb_flexion": 5, "thumb_abduction": 4}
DEFAULT_SAMPLES = 1000
DEFAULT_SEED = 20031
CRITERIA = ("quadratic", "polynomial")
REACTION_JOINTS = ("wrist", *(f"cmc{d}" for d in range(1, 6)), *(f"mcp{d}" for d in range(1, 6)))
STANDARD = "standard"
# r(eps) grids: reactions relative to the standard model (fraction), on-/off-sets in s
EPS_RELATIVE = tuple(round(0.01 * k, 2) for k in range(51))
EPS_TIME_S = tuple(round(0.01 * k, 2) for k in range(51))


# -- the study's inputs -------------------------------------------------------------------------

def sample_matrix(params: list[perturbation.Parameter], n: int, seed: int) -> np.ndarray:
    """(n, len(params)) Latin-hypercube sample of ``params``: ``LatinHypercube(d, seed=seed)``
    points in the unit cube through each truncated normal's inverse CDF; PCSA in mm^2, site
    displacements in mm."""
    from scipy.stats import qmc, truncnorm

    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        raise ValueError(f"samples={n!r}: a whole number >= 1 is required")
    if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        raise ValueError(f"seed={seed!r}: a whole number >= 0 is required")
    u = qmc.LatinHypercube(d=len(params), seed=seed).random(n)
    lower = np.array([p.lower for p in params])
    upper = np.array([p.upper for p in params])
    z = truncnorm.ppf(u, lower, upper)
    return np.array([p.mean for p in params]) + z * np.array([p.sd for p in params])


def _config(spec: Mapping[str, Any]) -> ModelConfig:
    return ModelConfig(**spec["model"]["config"])


_HORIZON_TEXT = {"frame": "frame by frame",
                 "trial": "over each whole trial with first-order activation dynamics"}


def _recruitment(criterion: str, horizon: str = "frame") -> he.Recruitment:
    if criterion == "polynomial":
        return he.Recruitment(criterion="polynomial", power=comparison.RECRUITMENT_POWER,
                              horizon=horizon)
    return he.Recruitment(horizon=horizon)


def _check_trials(trials: list[str] | None) -> list[str]:
    trials = list(TRIALS) if trials is None else list(trials)
    unknown = [t for t in trials if t not in TRIALS]
    if unknown or not trials or len(set(trials)) != len(trials):
        raise ValueError(f"trials {', '.join(trials) or '(none)'}: unknown or repeated; "
                         f"allowed: {', '.join(TRIALS)} (each once)")
    return trials


def build_study(samples: int = DEFAULT_SAMPLES, trials: list[str] | None = None,
                seed: int = DEFAULT_SEED, criterion: str = "quadratic",
                config: ModelConfig | None = None, horizon: str = "frame") -> Study:
    """The study: its spec (parameters, seed, trials, criterion, recruitment horizon
    (``he.Recruitment.horizon``), model configuration, frame rate, package version), the
    sample matrix as ``arrays["samples"]`` and the tasks (the standard model and every sample,
    for each trial)."""
    trials = _check_trials(trials)
    if criterion not in CRITERIA:
        raise ValueError(f"criterion={criterion!r}; allowed: {', '.join(CRITERIA)}")
    _recruitment(criterion, horizon)  # a bad horizon is refused before any work
    config = config or ModelConfig()
    model = he.build(config=config)
    params = perturbation.parameters(model)
    matrix = sample_matrix(params, samples, seed)
    config_dict = {"paths": config.paths, "representatives": config.representatives,
                   "finger_rhythm": config.finger_rhythm,
                   "cubital_angle_deg": config.cubital_angle_deg, "shoulder": config.shoulder,
                   "specific_tension_n_per_mm2": config.specific_tension_n_per_mm2,
                   "web_skin_posture_rad": config.web_skin_posture_rad}
    spec = {
        "study": NAME, "samples": samples, "seed": seed, "trials": trials,
        "trial_tasks": {t: TRIALS[t] for t in trials}, "criterion": criterion,
        "horizon": horizon,
        "recruitment_power": comparison.RECRUITMENT_POWER if criterion == "polynomial" else 2.0,
        "rate_hz": comparison.MODEL_RATE_HZ, "reaction_joints": list(REACTION_JOINTS),
        "model": {"config": config_dict, "subject": "reference"},
        "parameters": [p.to_dict() for p in params],
        "excluded_sites": perturbation.excluded_sites(model),
        "sampling": "scipy.stats.qmc.LatinHypercube(d, seed) -> truncnorm.ppf",
        "version": he.__version__,
    }
    tasks = [Task(f"{STANDARD}/{t}", {"sample": -1, "trial": t}) for t in trials]
    tasks += [Task(f"s{i:04d}/{t}", {"sample": i, "trial": t})
              for i in range(samples) for t in trials]
    return Study(NAME, spec, tasks, evaluate, arrays={"samples": matrix})


# -- evaluation (runs in the workers) -----------------------------------------------------------

class _Worker:
    """One worker process's set-up: the standard model, its ``Perturbation``, the motions and
    the standard model's outputs per trial (computed on first use, always from the standard
    model, so that they do not depend on the tasks run before)."""

    def __init__(self, spec: Mapping[str, Any]) -> None:
        self.spec = spec
        self.model = he.build(config=_config(spec))
        self.params = [perturbation.Parameter.from_dict(p) for p in spec["parameters"]]
        self.perturbation = perturbation.Perturbation(self.model, self.params)
        self.recruitment = _recruitment(spec["criterion"], spec.get("horizon", "frame"))
        self._motions: dict[str, he.Motion] = {}
        self._standard: dict[str, dict[str, Any]] = {}

    def motion(self, trial: str) -> he.Motion:
        if trial not in self._motions:
            path = datasets.DATA_DIR / "examples" / f"task{self.spec['trial_tasks'][trial]}.mot"
            motion = he.Motion.from_file(path, model=self.model)
            self._motions[trial] = comparison._motion_at_rate(motion, self.spec["rate_hz"],
                                                               path)
        return self._motions[trial]

    def replay(self, trial: str) -> he.Results:
        with warnings.catch_warnings():  # frames with reserves are counted in the outputs
            warnings.simplefilter("ignore", ReservesWarning)
            return he.replay(self.model, self.motion(trial), recruitment=self.recruitment)

    def standard(self, trial: str) -> dict[str, Any]:
        """The standard model's envelopes, periods per channel and active mask of ``trial``."""
        if trial not in self._standard:
            self.perturbation.reset()
            results = self.replay(trial)
            envelopes, periods = _envelopes(self.model, results)
            mask = np.zeros(len(results.time), dtype=bool)
            for p in periods.values():
                mask |= active_mask(p, results.time)
            if not mask.any():  # no channel active: average over the whole trial
                mask[:] = True
            self._standard[trial] = {"periods": periods, "mask": mask}
        return self._standard[trial]


def _envelopes(model: he.Model, results: he.Results
               ) -> tuple[dict[str, np.ndarray], dict[str, list[tuple[float, float]]]]:
    envelopes = comparison.model_envelopes(results.time, results.activation, results.muscles,
                                           model.muscle_groups)
    rate = (len(results.time) - 1) / (results.time[-1] - results.time[0])
    periods = {ch: detect_onsets(e, rate, start_s=float(results.time[0]),
                                 min_level=comparison.MODEL_MIN_LEVEL)
               for ch, e in envelopes.items()}
    return envelopes, periods


def _matched(reference: list[tuple[float, float]], candidate: list[tuple[float, float]]
             ) -> tuple[np.ndarray, np.ndarray]:
    """On- and off-set differences (candidate minus reference, s) per reference period, NaN
    where the reference period has no match."""
    d = onset_differences(reference, candidate)
    on, off = np.full(len(reference), np.nan), np.full(len(reference), np.nan)
    for k, (i, _) in enumerate(d["pairs"]):
        on[i], off[i] = d["onset_differences_s"][k], d["offset_differences_s"][k]
    return on, off


def outputs(model: he.Model, results: he.Results, standard: Mapping[str, Any]) -> dict[str, Any]:
    """The outputs of one replay (see the module docstring) against the standard model's
    periods and active mask ``standard`` (``{"periods": channel -> [(on, off)], "mask"}``)."""
    envelopes, periods = _envelopes(model, results)
    mask = standard["mask"]
    out: dict[str, Any] = {}
    for ch, e in envelopes.items():
        out[f"activation_mean_{ch}"] = float(np.mean(e[mask]))
        out[f"activation_max_{ch}"] = float(np.max(e))
        out[f"envelope_{ch}"] = e
        out[f"onsets_{ch}"] = np.array([p[0] for p in periods[ch]], dtype=float)
        out[f"offsets_{ch}"] = np.array([p[1] for p in periods[ch]], dtype=float)
        on, off = _matched(standard["periods"][ch], periods[ch])
        out[f"onset_diff_{ch}"], out[f"offset_diff_{ch}"] = on, off
    weight = model.subject.weight_n
    for joint in REACTION_JOINTS:
        force = np.linalg.norm(results.joint_reaction[joint][:, :3], axis=1)
        out[f"reaction_{joint}"] = float(100.0 * np.nanmean(force[mask]) / weight)
    status = np.array(results.status)
    out["frames"] = int(len(status))
    out["frames_not_solved"] = int(np.sum(status != "solved"))
    reserve = np.abs(results.reserve)
    out["max_reserve_nm"] = float(np.nanmax(reserve)) if np.isfinite(reserve).any() else math.nan
    return out


def _worker_key(spec: Mapping[str, Any]) -> str:
    """What a worker's set-up depends on: the spec less the sample count, seed and trial list
    (studies that differ only there share it)."""
    same = {k: v for k, v in spec.items()
            if k not in ("samples", "seed", "trials") and not k.startswith("_")}
    text = json.dumps(same, sort_keys=True, default=str)
    return "sensitivity:" + hashlib.sha256(text.encode()).hexdigest()


def evaluate(spec: dict[str, Any], task: Task) -> dict[str, Any]:
    """One task: the standard model (``sample`` -1) or sample ``sample`` of the matrix, replayed
    on ``trial``; the outputs of ``outputs``. Deterministic: the model is reset to the standard
    before each sample and the standard's outputs come from the standard model only."""
    worker = cached(_worker_key(spec), lambda: _Worker(spec))
    trial, sample = task.params["trial"], int(task.params["sample"])
    if trial not in spec["trial_tasks"]:
        raise ValueError(f"task {task.key}: trial {trial!r} is not in the study")
    standard = worker.standard(trial)
    try:
        if sample < 0:
            worker.perturbation.reset()
        else:
            worker.perturbation.apply(spec_arrays(spec)["samples"][sample])
        results = worker.replay(trial)
        return outputs(worker.model, results, standard)
    finally:
        worker.perturbation.reset()


# -- summary, figures, report ------------------------------------------------------------------

def _split(key: str) -> tuple[str, str]:
    sample, trial = key.split("/", 1)
    return sample, trial


def _stats(values: np.ndarray) -> dict[str, float]:
    v = values[np.isfinite(values)]
    if len(v) == 0:
        return {"n": 0, "mean": math.nan, "sd": math.nan, "cv": math.nan, "min": math.nan,
                "max": math.nan}
    mean = float(np.mean(v))
    sd = float(np.std(v, ddof=1)) if len(v) > 1 else math.nan
    return {"n": int(len(v)), "mean": mean, "sd": sd,
            "cv": sd / abs(mean) if mean != 0 and math.isfinite(sd) else math.nan,
            "min": float(np.min(v)), "max": float(np.max(v))}


def _json_safe(obj: Any) -> Any:
    """NaN and infinities as None (strict JSON)."""
    if isinstance(obj, dict):
        return {k: _json_safe(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_json_safe(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def summarize(spec: Mapping[str, Any], results: Mapping[str, Mapping[str, Any]],
              failed: Mapping[str, str]) -> dict[str, Any]:
    """The study's summary, a pure function of its spec, results (key -> result) and failures
    (key -> message): per trial and scalar output the standard model's value and the mean, SD,
    CV, min, max and count over the samples; r(eps) of each reaction (relative to the standard
    model, ``EPS_RELATIVE``) and of the on-/off-set differences per channel (pooled over the
    standard model's periods and the samples, ``EPS_TIME_S``); the failures. NaN is null."""
    out: dict[str, Any] = {"study": NAME, "samples": spec["samples"], "seed": spec["seed"],
                           "criterion": spec["criterion"],
                           "horizon": spec.get("horizon", "frame"),
                           "parameters": len(spec["parameters"]),
                           "eps_relative": list(EPS_RELATIVE), "eps_time_s": list(EPS_TIME_S),
                           "trials": {}}
    for trial in spec["trials"]:
        std = results.get(f"{STANDARD}/{trial}")
        keys = sorted(k for k in results if _split(k)[1] == trial and _split(k)[0] != STANDARD)
        rows = [results[k] for k in keys]
        names = sorted({n for r in rows for n, v in r.items() if not isinstance(v, np.ndarray)
                        and not isinstance(v, str)})
        outputs_: dict[str, Any] = {}
        for name in names:
            values = np.array([float(r.get(name, math.nan)) for r in rows], dtype=float)
            entry = _stats(values)
            entry["standard"] = float(std[name]) if std is not None and name in std else math.nan
            outputs_[name] = entry
        r_react: dict[str, list[float]] = {}
        for joint in spec["reaction_joints"]:
            name = f"reaction_{joint}"
            ref = float(std[name]) if std is not None and name in std else math.nan
            values = np.array([float(r.get(name, math.nan)) for r in rows], dtype=float)
            r_react[joint] = reliability.r_curve(
                reliability.relative_differences(values, ref), np.array(EPS_RELATIVE)).tolist()
        r_on: dict[str, list[float]] = {}
        r_off: dict[str, list[float]] = {}
        channels = sorted({n.removeprefix("onset_diff_") for r in rows for n in r
                           if n.startswith("onset_diff_")})
        for ch in channels:
            for table, field in ((r_on, "onset_diff_"), (r_off, "offset_diff_")):
                pooled = [np.asarray(r.get(field + ch, []), dtype=float) for r in rows]
                d = np.concatenate(pooled) if pooled else np.array([])
                table[ch] = reliability.r_curve(d, np.array(EPS_TIME_S)).tolist()
        n_failed = sum(1 for k in failed if _split(k)[1] == trial)
        out["trials"][trial] = {"samples_done": len(rows), "samples_failed": n_failed,
                                "standard_done": std is not None, "outputs": outputs_,
                                "r_reaction": r_react, "r_onset": r_on, "r_offset": r_off}
    out["failed"] = {"count": len(failed), "messages": dict(sorted(failed.items()))}
    return _json_safe(out)


def figures(out_dir: Path, spec: Mapping[str, Any],
            results: Mapping[str, Mapping[str, Any]], summary: Mapping[str, Any]) -> list[str]:
    """Per trial: the distribution of each joint's reaction over the samples (box plot, the
    standard model's value marked), and the r(eps) curves (reactions; on-/off-sets). Paths
    relative to ``out_dir``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = []
    joints = list(spec["reaction_joints"])
    for trial in spec["trials"]:
        s = summary["trials"][trial]
        rows = [r for k, r in results.items() if _split(k)[1] == trial
                and _split(k)[0] != STANDARD]
        data = [np.array([r[f"reaction_{j}"] for r in rows if f"reaction_{j}" in r], float)
                for j in joints]
        data = [d[np.isfinite(d)] for d in data]
        fig, ax = plt.subplots(figsize=(10, 4))
        try:
            if any(len(d) for d in data):
                ax.boxplot([d if len(d) else [np.nan] for d in data], showfliers=True)
            std = [s["outputs"].get(f"reaction_{j}", {}).get("standard") for j in joints]
            ax.plot(range(1, len(joints) + 1), [np.nan if v is None else v for v in std], "D",
                    color="tab:red", label="standard model")
            ax.set_xticks(range(1, len(joints) + 1), joints)
            ax.set_ylabel("mean joint reaction force (% body weight)")
            ax.set_title(f"{trial}: {len(rows)} samples, averaged over the standard model's "
                         "active periods", fontsize=9)
            ax.legend(fontsize=8)
            fig.tight_layout()
            name = f"reactions_{trial}.png"
            save_png(fig, out_dir / name)
            names.append(name)
        finally:
            plt.close(fig)
        fig, axes = plt.subplots(1, 3, figsize=(13, 4))
        try:
            for j, r in s["r_reaction"].items():
                axes[0].plot(summary["eps_relative"], r, label=j, lw=1)
            axes[0].set_xlabel("eps (relative to the standard model)")
            axes[0].set_title("joint reactions", fontsize=9)
            for ax, table, label in ((axes[1], s["r_onset"], "on-sets"),
                                     (axes[2], s["r_offset"], "off-sets")):
                for ch, r in table.items():
                    ax.plot(summary["eps_time_s"], r, label=ch, lw=1)
                ax.set_xlabel("eps (s)")
                ax.set_title(label, fontsize=9)
            for ax in axes:
                ax.set_ylim(-0.02, 1.02)
                ax.set_ylabel("r(eps) = P(-eps < m - c < eps)")
                ax.legend(fontsize=6, ncol=2)
            fig.suptitle(f"{trial}: model reliability against the standard model "
                         "(Rebba & Mahadevan 2008)", fontsize=10)
            fig.tight_layout()
            name = f"r_eps_{trial}.png"
            save_png(fig, out_dir / name)
            names.append(name)
        finally:
            plt.close(fig)
    return names


def _fmt(v: Any, digits: int = 3) -> str:
    return "n/a" if v is None else f"{v:.{digits}g}"


def report_sections(spec: Mapping[str, Any], summary: Mapping[str, Any],
                    figure_names: list[str]) -> list[tuple[str, str, list[str]]]:
    """The report's sections for ``hand_elbow.studies.report.write_report``."""
    n_site = sum(1 for p in spec["parameters"] if p["kind"] == "site") // 3
    n_pcsa = sum(1 for p in spec["parameters"] if p["kind"] == "pcsa")
    sections = [("Set-up", (
        f"{spec['samples']} Latin-hypercube samples (seed {spec['seed']}) of "
        f"{len(spec['parameters'])} parameters: {n_pcsa} PCSA and {n_site} attachment sites x 3 "
        "directions (Havelkova et al. 2020; normal, truncated at +-3 SD); "
        f"{len(spec['excluded_sites'])} origin/insertion sites are not perturbed (pulley or wrap "
        "ends, the lumbrical origins on the FDP, the extensor-mechanism insertions: spec.json "
        f"`excluded_sites`). Trials: {', '.join(spec['trials'])}, replayed at "
        f"{spec['rate_hz']:g} frames/s with the {spec['criterion']} criterion, recruited "
        f"{_HORIZON_TEXT[spec.get('horizon', 'frame')]}. Failed tasks: "
        f"{summary['failed']['count']}."), [])]
    for trial in spec["trials"]:
        s = summary["trials"][trial]
        lines = [f"{s['samples_done']} samples done, {s['samples_failed']} failed.", "",
                 "| joint | standard (% BW) | mean | SD | CV |", "|---|---|---|---|---|"]
        for joint in spec["reaction_joints"]:
            o = s["outputs"].get(f"reaction_{joint}", {})
            lines.append(f"| {joint} | {_fmt(o.get('standard'))} | {_fmt(o.get('mean'))} | "
                         f"{_fmt(o.get('sd'))} | {_fmt(o.get('cv'))} |")
        lines += ["", "| channel | standard mean activation | mean | SD | CV |",
                  "|---|---|---|---|---|"]
        for name in sorted(n for n in s["outputs"] if n.startswith("activation_mean_")):
            o = s["outputs"][name]
            lines.append(f"| {name.removeprefix('activation_mean_')} | "
                         f"{_fmt(o.get('standard'))} | {_fmt(o.get('mean'))} | "
                         f"{_fmt(o.get('sd'))} | {_fmt(o.get('cv'))} |")
        figs = [f for f in figure_names if f.endswith(f"_{trial}.png")]
        sections.append((f"Trial {trial}", "\n".join(lines), figs))
    messages = summary["failed"]["messages"]
    text = "None." if not messages else "\n".join(
        f"- `{k}`: {v}" for k, v in list(messages.items())[:50])
    if len(messages) > 50:
        text += f"\n- ... and {len(messages) - 50} more (summary.json)"
    sections.append(("Failed tasks", text, []))
    return sections


def write_outputs(run: StudyRun, spec: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """``summary.json`` (``summarize``, a pure function of the results, plus this run's
    ``elapsed_s``), the figures and
    ``report.md``/``report.html`` in the study folder. Returns the summary."""
    from hand_elbow.studies.report import write_report

    spec = run.spec if spec is None else spec
    results = run.results()
    summary = summarize(spec, results, run.failed)
    out_dir = Path(run.out_dir)
    write_text(out_dir / "summary.json", json.dumps(
        {**summary, "elapsed_s": float(run.elapsed_s)}, indent=1, sort_keys=True) + "\n")
    names = figures(out_dir, spec, results, summary)
    write_report(out_dir, "Sensitivity to anatomical uncertainty",
                 report_sections(spec, summary, names))
    return summary


def run(samples: int = DEFAULT_SAMPLES, trials: list[str] | None = None,
        seed: int = DEFAULT_SEED, criterion: str = "quadratic", *, out: str | Path,
        horizon: str = "frame", **engine: Any) -> tuple[StudyRun, dict[str, Any]]:
    """Build, run (or resume) the study into ``out`` (``engine``: ``run_study``'s options) and
    write its summary, figures and report."""
    study = build_study(samples, trials, seed, criterion, horizon=horizon)
    result = run_study(study, out, **engine)
    return result, write_outputs(result, study.spec)


# -- command line -------------------------------------------------------------------------------

def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``hand-elbow study sensitivity`` (the engine adds --out, --workers, ...)."""
    parser.add_argument("--samples", type=int, default=DEFAULT_SAMPLES,
                        help=f"Latin-hypercube samples (default {DEFAULT_SAMPLES})")
    parser.add_argument("--trials", default=",".join(TRIALS),
                        help=f"comma-separated trials (default {','.join(TRIALS)})")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED,
                        help=f"seed of the Latin hypercube (default {DEFAULT_SEED})")
    parser.add_argument("--criterion", choices=CRITERIA, default="quadratic",
                        help="recruitment: quadratic (default) or polynomial power 5 as the "
                             "EMG validation (over ten times slower)")
    parser.add_argument("--horizon", choices=("frame", "trial"), default="frame",
                        help="recruitment frame by frame (default) or each trial as one QP "
                             "with activation dynamics (several times slower)")


def run_from_args(args: argparse.Namespace) -> int:
    """Run the study from parsed arguments; prints the wrist reaction of each trial and where the
    outputs are (``hand-elbow study`` prints the engine's summary after it)."""
    from hand_elbow.studies.cli import engine_options

    trials = [t.strip() for t in args.trials.split(",") if t.strip()]
    result, summary = run(args.samples, trials, args.seed, args.criterion,
                          horizon=args.horizon, **engine_options(args))
    for trial, s in summary["trials"].items():
        wrist = s["outputs"].get("reaction_wrist", {})
        print(f"  {trial}: {s['samples_done']} samples, wrist reaction "
              f"{_fmt(wrist.get('mean'))} +- {_fmt(wrist.get('sd'))} % BW (standard "
              f"{_fmt(wrist.get('standard'))})")
    print(f"  summary.json, report.md, report.html in {result.out_dir}")
    return 0


# -- benchmark ----------------------------------------------------------------------------------

def _median_s(fn: Any, repeat: int) -> float:
    import time

    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return float(np.median(times))


def benchmark(samples: int = 40, workers: int = 2, criterion: str = "quadratic",
              seed: int = DEFAULT_SEED, target_samples: int = DEFAULT_SAMPLES,
              out_dir: str | Path | None = None) -> dict[str, Any]:
    """Timings of the study on this machine (s; ``hand-elbow bench sensitivity`` records them
    with the machine):

    - ``perturb_s``: applying one sample by each way (``perturbation``): the in-place edit of
      the compiled model (the study's), the rebuild from a perturbed anatomy spec, the edited
      and recompiled MjSpec, and ``he.build`` itself, medians of 5;
    - ``per_task_s``: per trial, in this process, the median over 3 samples of the perturbation,
      the replay and the outputs of one task, and the store write of one task's result
      (``hand_elbow.studies.store``; the median of writing 3 records one part file each);
    - ``study``: ``samples`` samples x the three trials through ``run_study`` with ``workers``
      processes into a fresh folder, its elapsed time, and that extrapolated to
      ``target_samples`` (elapsed / tasks x tasks of the target; the workers' start-up is
      counted once in both) against the 15-minute target."""
    import tempfile
    import time

    from hand_elbow.studies.store import Record, Store, describe, normalize
    study = build_study(samples, None, seed, criterion)
    spec = study.spec
    params = [perturbation.Parameter.from_dict(p) for p in spec["parameters"]]
    model = he.build(config=_config(spec))
    values = study.arrays["samples"][0]
    cheap = perturbation.Perturbation(he.build(config=_config(spec)), params)
    perturb = {"in_place_edit": _median_s(lambda: cheap.apply(values), 5),
               "rebuild_from_spec": _median_s(
                   lambda: perturbation.rebuild(model, params, values, "spec"), 5),
               "mjspec_edit_recompile": _median_s(
                   lambda: perturbation.rebuild(model, params, values, "mjspec"), 5),
               "he_build": _median_s(lambda: he.build(config=_config(spec)), 5)}
    worker = _Worker(spec)
    per_task: dict[str, dict[str, float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        store = Store(Path(tmp) / "store")
        store.open(describe("bench", {}, {}, [], he.__version__), {}, [])
        for trial in spec["trials"]:
            standard = worker.standard(trial)
            split: dict[str, list[float]] = {"perturb": [], "replay": [], "outputs": [],
                                             "write": []}
            for i in range(min(3, samples)):
                t0 = time.perf_counter()
                worker.perturbation.apply(study.arrays["samples"][i])
                t1 = time.perf_counter()
                results = worker.replay(trial)
                t2 = time.perf_counter()
                out = outputs(worker.model, results, standard)
                t3 = time.perf_counter()
                store.write([Record(f"s{i:04d}/{trial}", "ok", None, 1, normalize(out))])
                t4 = time.perf_counter()
                worker.perturbation.reset()
                for name, a, b in (("perturb", t0, t1), ("replay", t1, t2),
                                   ("outputs", t2, t3), ("write", t3, t4)):
                    split[name].append(b - a)
            per_task[trial] = {k: float(np.median(v)) for k, v in split.items()}
    folder = Path(out_dir) if out_dir is not None else Path(tempfile.mkdtemp(prefix="sens_"))
    run_ = run_study(study, folder / "study", workers=workers, progress=False)
    n_tasks = len(study.tasks)
    target_tasks = len(spec["trials"]) * (target_samples + 1)
    extrapolated = run_.elapsed_s / n_tasks * target_tasks
    return {
        "criterion": criterion, "workers": workers,
        "parameters": len(params), "perturb_s": perturb, "per_task_s": per_task,
        "study": {"samples": samples, "trials": spec["trials"], "tasks": n_tasks,
                  "elapsed_s": run_.elapsed_s, "failed": run_.counts["failed"],
                  "target_samples": target_samples,
                  "extrapolated_elapsed_s": extrapolated,
                  "target_s": 900.0, "over_target_factor": extrapolated / 900.0},
        "command": f"python benchmarks/sensitivity.py --samples {samples} --workers {workers} "
                   f"--criterion {criterion}",
    }
