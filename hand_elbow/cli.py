"""The ``hand-elbow`` command line.

Exit status: 0 on success, 2 on bad input (one line on stderr; ``--debug`` adds the traceback),
1 on an internal error.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import traceback
from pathlib import Path

from tqdm import tqdm

from hand_elbow.formats.atomic import write_text
from hand_elbow.model.config import PATHS, REPRESENTATIVES, SHOULDER, ModelConfig
from hand_elbow.scaling.subject import SIDES, Subject


def _subject(args: argparse.Namespace) -> Subject:
    if args.subject:
        subject = Subject.from_toml(args.subject)
        return subject if args.side is None else Subject(**{**subject.__dict__,
                                                              "side": args.side})
    ref = Subject.reference()
    given = {k: getattr(args, k) for k in ("height_m", "mass_kg", "hand_length_m",
                                           "hand_breadth_m") if getattr(args, k) is not None}
    side = args.side or "right"
    if not given:
        return Subject(**{**ref.__dict__, "side": side})
    # A subject of one's own: the reference values for what is not given, no measured arm
    # segment lengths (population fractions are used instead).
    values = {"height_m": ref.height_m, "mass_kg": ref.mass_kg,
              "hand_length_m": ref.hand_length_m, "hand_breadth_m": ref.hand_breadth_m, **given}
    return Subject(side=side, **values)


def _config(args: argparse.Namespace) -> ModelConfig:
    return ModelConfig(paths=args.paths, representatives=args.representatives,
                       finger_rhythm=not args.no_finger_rhythm,
                       cubital_angle_deg=args.cubital_angle_deg, shoulder=args.shoulder)


def _model_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--subject", help="subject TOML file (see Subject.from_toml)")
    p.add_argument("--side", choices=SIDES, help="right (default) or left; overrides the file")
    p.add_argument("--height-m", type=float, dest="height_m")
    p.add_argument("--mass-kg", type=float, dest="mass_kg")
    p.add_argument("--hand-length-m", type=float, dest="hand_length_m")
    p.add_argument("--hand-breadth-m", type=float, dest="hand_breadth_m")
    p.add_argument("--paths", choices=PATHS, default="wrap")
    p.add_argument("--representatives", choices=REPRESENTATIVES, default="single")
    p.add_argument("--no-finger-rhythm", action="store_true")
    p.add_argument("--cubital-angle-deg", type=float, default=10.0)
    p.add_argument("--shoulder", choices=SHOULDER, default="torque")


def cmd_build(args: argparse.Namespace) -> int:
    from hand_elbow.model.compiled import build

    model = build(_subject(args), _config(args))
    out = Path(args.out)
    if out.parent and not out.parent.is_dir():
        raise ValueError(f"--out {out}: folder {out.parent} does not exist")
    model.save_xml(out)
    print(f"wrote {out}: {model!r}, total mass {model.mj_model.body_mass.sum():.2f} kg")
    return 0


def cmd_mjcf(args: argparse.Namespace) -> int:
    from hand_elbow.tools.mjcf_export import reference_models

    for path in reference_models(Path(args.out) if args.out else None):
        print(f"wrote {path}")
    return 0


def cmd_picture(args: argparse.Namespace) -> int:
    from hand_elbow.model.compiled import build
    from hand_elbow.tools import picture

    try:
        path = picture.render(build(_subject(args), _config(args)), args.out)
    except RuntimeError as exc:
        print(f"hand-elbow picture: {exc}", file=sys.stderr)
        return 1
    print(f"wrote {path}")
    return 0


def cmd_validate(args: argparse.Namespace) -> int:
    from hand_elbow import validation
    from hand_elbow.model.compiled import build

    if args.list:
        titles = validation._experiments()
        for name in validation.EXPERIMENTS:
            print(f"{name:28s} {titles[name][1]}")
        print(f"{'emg':28s} EMG on/off-set comparison on a user's recording "
              "(validate emg --emg FILE --motion FILE)")
        return 0
    model = build(_subject(args), _config(args))
    if args.what == "emg":
        from hand_elbow.validation import emg

        if not (args.emg and args.motion):
            raise ValueError("validate emg needs --emg FILE.csv and --motion FILE")
        comparison = emg.run_emg(model, args.emg, args.motion, horizon=args.horizon)
        print(json.dumps(comparison.summary, indent=2, default=str))
        if args.out:
            out = Path(args.out)
            out.mkdir(parents=True, exist_ok=True)
            write_text(out / "emg_summary.json",
                         json.dumps(comparison.summary, indent=2, default=str) + "\n")
            print(f"wrote {comparison.plot(out / 'emg.png')} and {out / 'emg_summary.json'}")
        return 0
    if args.what:
        raise ValueError(f"validate {args.what!r}: the only subcommand is 'emg'; choose "
                         "experiments with --only NAME,... (see --list)")
    if not args.out:
        raise ValueError("validate needs --out DIR for the report")
    out = Path(args.out)
    if not out.parent.is_dir():
        raise ValueError(f"--out {out}: its folder {out.parent} does not exist")
    names = [n.strip() for n in args.only.split(",") if n.strip()] if args.only else None
    outcome = validation.run(names, out, model, progress=_Progress("validate", "experiments"))
    for name, result in outcome.results.items():
        c = result.counts()
        print(f"{name:28s} {result.passed:3d} / {result.judged:3d} inside their bands "
              f"(published {c['passed_published']}/{c['judged_published']}, this project's "
              f"{c['passed_own']}/{c['judged_own']}; {c['by_construction']} by construction, "
              "not counted)")
    for name, error in outcome.failures.items():
        print(f"{name:28s} FAILED: {error.strip().splitlines()[-1]}")
    print(f"wrote {out / 'report.md'}, {out / 'report.html'}, {out / 'summary.json'} and "
          f"{len(outcome.files) - 3} figures")
    return 0 if outcome.ok else 1


class _Progress:
    """A tqdm progress bar on stderr, with the rate and the time left, on a terminal;
    elsewhere (a log, a pipe) one line when done. Called as ``progress(done, total[, item])``."""

    def __init__(self, label: str, unit: str = "frames") -> None:
        self.label, self.unit = label, unit
        self.bar: tqdm | None = None
        self.live = sys.stderr.isatty()
        self.start = time.perf_counter()

    def __call__(self, done: int, total: int, item: str = "") -> None:
        if self.live:
            if self.bar is None:
                self.bar = tqdm(total=total, desc=self.label, unit=f" {self.unit}",
                                file=sys.stderr, dynamic_ncols=True, leave=True)
            if item:
                self.bar.set_postfix_str(item, refresh=False)
            self.bar.update(done - self.bar.n)
            if done >= total:
                self.bar.close()
        elif done == total:
            print(tqdm.format_meter(done, total, time.perf_counter() - self.start,
                                    prefix=self.label, unit=f" {self.unit}"),
                  file=sys.stderr, flush=True)


def cmd_replay(args: argparse.Namespace) -> int:
    from hand_elbow import pipeline
    from hand_elbow.recruitment import Recruitment

    trial = Path(args.trial)
    done = pipeline.run(
        trial, _subject(args), _config(args), out=args.out, static=args.static,
        markers=args.markers, calibrate=not args.no_calibrate,
        scale_from_static=args.scale_from_static, web_skin_from_static=args.web_skin_from_static,
        forces=args.forces,
        recruitment=Recruitment(criterion=args.criterion, horizon=args.horizon,
                                trial_solver=args.trial_solver),
        cutoff_hz=args.cutoff_hz, marker_cutoff_hz=args.marker_cutoff_hz,
        free_valgus=args.free_valgus, progress=_Progress(f"replay {trial.name}"))
    if args.scale_from_static:
        print("scaled from the static trial: " + ", ".join(
            f"{k} {v:.3f} m" for k, v in done.model.subject.segment_lengths_m.items()))
    print(_summary_text(done.summary))
    print("wrote " + ", ".join(str(f) for f in done.files))
    return 0 if done.summary["failed"] == 0 else 1


def _summary_text(s: dict) -> str:
    """The summary of ``pipeline.summarize`` as the lines ``replay`` prints."""
    unconverged = f"{s['not_converged']} not converged, " if s.get("not_converged") else ""
    lines = [f"frames {s['frames']}: {s['solved']} solved, {s['solved_with_reserves']} with "
             f"reserves, {unconverged}{s['failed']} failed"]
    if s["largest_reserves_nm"]:
        lines.append("largest reserves: " + ", ".join(
            f"{d} {v:.3g} N m" for d, v in s["largest_reserves_nm"].items()))
    if "inverse_kinematics" in s:
        ik = s["inverse_kinematics"]
        lines.append(f"inverse kinematics: {ik['markers']} markers, marker RMS median "
                     f"{ik['median_marker_rms_mm']:.2f} mm (max {ik['max_marker_rms_mm']:.2f}), "
                     f"{ik['flagged_frames']} frames flagged, base {ik['base']}")
    if "marker_placement" in s:
        mp = s["marker_placement"]
        lines.append(f"marker placement ({mp['mode']}): RMS {mp['rms_before_mm']:.2f} -> "
                     f"{mp['rms_after_mm']:.2f} mm")
    lines.append("peak joint reactions: " + ", ".join(
        f"{p['joint']} {p['force_n']:.0f} N ({p['percent_body_weight']:.0f} % BW)"
        for p in s["peak_joint_reactions"][:3]))
    return "\n".join(lines)


def cmd_markers(args: argparse.Namespace) -> int:
    import dataclasses

    import numpy as np

    from hand_elbow.formats import read_markers
    from hand_elbow.mocap.markers import MarkerSet, default_set_for, infer_side, match_labels
    from hand_elbow.model.compiled import build

    side = args.model_side or args.side
    if args.action == "default":
        if not args.out:
            raise ValueError("markers default needs --out FILE.toml")
        model = build(_subject(args), _config(args))
        print(f"wrote {MarkerSet.from_model(model).to_toml(args.out, model)}")
        return 0
    if not args.trial:
        raise ValueError("markers check needs a recording (TRIAL.c3d or .trc)")
    recording = read_markers(args.trial)
    how = "given"
    if side is None:  # the recording's own side; ambiguous -> ValueError (exit 2)
        side, how = infer_side(recording.names), "inferred from the labels"
        if side is None:
            side, how = "right", "no side-prefixed labels: the default"
    subject = _subject(args)
    model = build(dataclasses.replace(subject, side=side), _config(args))
    marker_set = MarkerSet.load(args.markers, model) if args.markers else \
        default_set_for(model, recording.names)
    found = match_labels(recording.names, marker_set, side)
    body = {mk.name: mk.body for mk in marker_set.markers}
    missing = {n: float(np.isnan(recording.marker(n)).any(axis=1).mean())
               for n in recording.names}
    print(f"{args.trial}: {len(recording.names)} labels, {len(recording.time)} frames at "
          f"{recording.rate_hz:g} Hz, units {recording.file_units}; model: {side} arm ({how}); "
          f"marker set: {marker_set.source or args.markers} ({len(marker_set.names)} markers)")
    print(f"used ({len(found.used)}): label -> model marker, body")
    width = max([len(n) for n in recording.names] + [5])
    for label, target in found.used.items():
        note = f"  (missing in {missing[label]:.0%} of frames)" if missing[label] > 0.5 else ""
        print(f"  {label:<{width}} -> {target} on {body[target]}{note}")
    print(f"ignored ({len(found.ignored)}):")
    for label, why in found.ignored.items():
        print(f"  {label:<{width}}    {why}")
    absent = [n for n in marker_set.names if n not in set(found.used.values())]
    print(f"set markers not recorded: {', '.join(absent) if absent else '-'}")
    for note in found.notes:
        print(f"note: {note}")
    return 0


def cmd_rollout(args: argparse.Namespace) -> int:
    from hand_elbow import envs

    out = Path(args.out)
    if not out.parent.is_dir():
        raise ValueError(f"--out {out}: its folder {out.parent} does not exist")
    policy = args.policy if args.policy in ("zero", "random") else Path(args.policy)
    if isinstance(policy, Path) and not policy.is_file():
        raise ValueError(f"--policy {policy}: no such file; allowed: zero, random or an .npy "
                         "file of actions (steps, n_actions)")
    out.mkdir(exist_ok=True)
    try:
        summary = envs.rollout(args.task, args.steps, policy, out, seed=args.seed,
                               render=args.render, width=args.width, height=args.height,
                               every=args.every)
    except RuntimeError as exc:
        if "offscreen" in str(exc):
            print(f"hand-elbow rollout: {exc}", file=sys.stderr)
            return 1
        raise
    print(f"{args.task}: {summary['steps']} steps ({summary['time_s']:.2f} s simulated) at "
          f"{summary['steps_per_second']:.0f} steps/s; NaN: {summary['nan']}; warnings: "
          f"{summary['warnings'] or 'none'}; joint-limit violations: "
          f"{summary['limit_violation_steps']} steps; mean reward {summary['mean_reward']:.3f}"
          + (f"; {summary['frames']} frames" if summary["frames"] else ""))
    print("wrote " + ", ".join(str(f) for f in summary["files"]))
    return 0 if summary["physics_error"] is None and not summary["nan"] else 1


def cmd_examples(args: argparse.Namespace) -> int:
    from hand_elbow.tools.examples import write_default_marker_sets, write_examples

    folder = Path(args.out) if args.out else None
    for path in [*write_examples(folder), *write_default_marker_sets(folder)]:
        print(f"wrote {path}")
    return 0


class _Parser(argparse.ArgumentParser):
    """Bad arguments: one line on stderr and exit status 2 (no usage dump)."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def cmd_bench(args: argparse.Namespace) -> int:
    from hand_elbow.tools import benchmark

    if args.frames is not None and args.frames < 3:
        raise ValueError(f"--frames {args.frames}: at least 3 frames")
    benchmark.run(args.what, args.frames, args.repeat,
                  args.out, recording=args.recording, static=args.static,
                  markers=args.markers, samples=args.samples, workers=args.workers,
                  criterion=args.criterion)
    return 0


def cmd_readme(args: argparse.Namespace) -> int:
    from hand_elbow.tools import readme

    changed, missing = readme.update(args.readme, check=args.check, summary=args.summary,
                                     results_dir=args.results)
    for name in missing:
        print(f"note: the README has no generated block {name!r} "
              f"({readme.begin_marker(name)} ... {readme.end_marker(name)})")
    if args.check:
        for name in changed:
            print(f"stale: generated block {name!r} differs from what the program renders "
                  "now (run `hand-elbow readme`)")
        return 1 if changed else 0
    print(f"rewrote {len(changed)} block(s): {', '.join(changed)}" if changed
          else "README blocks are up to date")
    return 0


def parser() -> argparse.ArgumentParser:
    p = _Parser(prog="hand-elbow", description="Musculoskeletal hand and elbow model on MuJoCo.")
    p.add_argument("--debug", action="store_true", help="show tracebacks")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    b = sub.add_parser("build", help="build a model and write its MJCF")
    _model_options(b)
    b.add_argument("--out", default="model.xml", help="output MJCF file (default model.xml)")
    b.set_defaults(func=cmd_build)
    m = sub.add_parser("mjcf", help="regenerate the reference models in mjcf/")
    m.add_argument("--out", help="folder to write to instead of the package's mjcf/")
    m.set_defaults(func=cmd_mjcf)
    pic = sub.add_parser("picture", help="render a PNG of a model offscreen (MUJOCO_GL=egl)")
    _model_options(pic)
    pic.add_argument("--out", default="model.png")
    pic.set_defaults(func=cmd_picture)
    bench = sub.add_parser("bench", help="run a benchmark (build time, recruitment frames/s, "
                           "elbow varus/valgus sweeps, motion-capture pipeline frames/s, "
                           "environment steps; postures: reserves of static postures, motions)")
    bench.add_argument("what", choices=("build", "recruitment", "elbow", "pipeline", "envs",
                                        "postures", "replay", "studies", "sensitivity",
                                        "elbow-stability"),
                       nargs="?",
                       default="recruitment")
    bench.add_argument("--frames", type=int, help="recruitment (default 200), replay (default "
                       "400): frames per run")
    bench.add_argument("--repeat", type=int, help="runs (default: the benchmark's own)")
    bench.add_argument("--out", help="JSON file (default benchmarks/results/<name>.json)")
    bench.add_argument("--recording", help="pipeline: a .c3d/.trc trial (default the bundled "
                       "C3D)")
    bench.add_argument("--static", help="pipeline: the recording's static trial for the marker "
                       "placement (default: placed on the trial)")
    bench.add_argument("--markers", help="pipeline: the recording's marker-set TOML (default "
                       "the model's set)")
    bench.add_argument("--samples", type=int, help="sensitivity: samples run (default 40; "
                       "fewer than 1,000 are extrapolated to 1,000)")
    bench.add_argument("--criterion", choices=("quadratic", "polynomial"),
                       help="sensitivity: the recruitment criterion (default the study's)")
    bench.add_argument("--workers", type=int, help="studies, sensitivity, elbow-stability: "
                       "worker processes (default 2)")
    bench.set_defaults(func=cmd_bench)
    rm = sub.add_parser("readme", help="render the README's generated blocks (validation, "
                        "performance, references) from the program's outputs")
    rm.add_argument("--check", action="store_true",
                    help="write nothing; exit 1 naming the stale blocks")
    rm.add_argument("--readme", help="README file (default: the repository's README.md)")
    rm.add_argument("--summary", help="a validation summary.json to use instead of running "
                    "the validation")
    rm.add_argument("--results", help="benchmark results folder (default benchmarks/results)")
    rm.set_defaults(func=cmd_readme)
    r = sub.add_parser("replay", help="replay a trial (markers or joint angles) to muscle, "
                       "ligament and joint reaction forces")
    r.add_argument("trial", help="a .c3d or .trc (markers) or .mot/.sto/.csv (angles) file")
    _model_options(r)
    r.add_argument("--markers", help="marker-set TOML, or 'default' / 'joint-centres' (default: "
                   "the default set, or the joint-centre set for joint-centre labels)")
    r.add_argument("--static", help="a static trial (.c3d/.trc) in the reference posture for "
                   "the marker placement (default: placement on 60 frames of the trial)")
    r.add_argument("--no-calibrate", action="store_true", help="use the set's offsets as given")
    r.add_argument("--scale-from-static", action="store_true",
                   help="measure the upper arm and forearm on the static trial")
    r.add_argument("--web-skin-from-static", action="store_true",
                   help="web skin's slack set built around the static trial's posture (a "
                        "relaxed hand)")
    r.add_argument("--forces", help="external loads (.csv or .c3d analog channels)")
    r.add_argument("--criterion", choices=("quadratic", "polynomial", "minmax"),
                   default="quadratic")
    r.add_argument("--horizon", choices=("frame", "trial"), default="frame",
                   help="recruit frame by frame, or the whole trial as one QP with activation "
                        "dynamics (quadratic or polynomial; default frame)")
    r.add_argument("--trial-solver", choices=("banded", "osqp", "clarabel"), default="banded",
                   help="with --horizon trial: the banded interior point (default), OSQP or "
                        "Clarabel; an answer that fails its KKT certificate goes to Clarabel")
    r.add_argument("--free-valgus", action="store_true",
                   help="find the varus/valgus angle from equilibrium")
    r.add_argument("--marker-cutoff-hz", type=float, default=6.0,
                   help="low-pass cut-off of the markers (default 6 Hz)")
    r.add_argument("--cutoff-hz", type=float, default=6.0,
                   help="low-pass cut-off of the joint angles before differentiation "
                   "(default 6 Hz)")
    r.add_argument("--out", required=True, help="output folder (created)")
    r.set_defaults(func=cmd_replay)
    mk = sub.add_parser("markers", help="marker sets: check one against a recording, or "
                        "write the default set")
    mk.add_argument("action", choices=("check", "default"))
    mk.add_argument("trial", nargs="?", help="recording to check (.c3d/.trc)")
    mk.add_argument("--markers", help="marker-set TOML, or 'default' / 'joint-centres' (default: "
                    "the default set, or the joint-centre set for joint-centre labels)")
    mk.add_argument("--model-side", choices=("right", "left"),
                    help="the modelled arm (default: inferred from the labels' side prefixes)")
    mk.add_argument("--out", help="for 'default': the TOML file to write")
    _model_options(mk)
    mk.set_defaults(func=cmd_markers)
    ro = sub.add_parser("rollout", help="run a dm_control task headless and write the "
                        "trajectory (optionally rendered frames)")
    ro.add_argument("--task", default="posture-tracking",
                    choices=("posture-tracking", "fingertip-press"))
    ro.add_argument("--steps", type=int, default=1000)
    ro.add_argument("--policy", default="zero", help="zero, random or FILE.npy of actions")
    ro.add_argument("--seed", type=int, default=0)
    ro.add_argument("--render", action="store_true",
                    help="render frames offscreen (needs MUJOCO_GL=egl or osmesa)")
    ro.add_argument("--width", type=int, default=320)
    ro.add_argument("--height", type=int, default=240)
    ro.add_argument("--every", type=int, default=10, help="render every N steps")
    ro.add_argument("--out", required=True, help="output folder (created)")
    ro.set_defaults(func=cmd_rollout)
    ex = sub.add_parser("examples", help="regenerate the bundled example trials")
    ex.add_argument("--out", help="folder (default: the package's datasets/examples)")
    ex.set_defaults(func=cmd_examples)
    v = sub.add_parser("validate", help="run the validation experiments and write a report")
    v.add_argument("what", nargs="?", help="'emg' for the EMG comparison of a recording")
    v.add_argument("--only", help="comma-separated experiment names (default: all)")
    v.add_argument("--list", action="store_true", help="list the experiments")
    v.add_argument("--out", help="folder for the report (created)")
    v.add_argument("--emg", help="for 'emg': the EMG recording (.csv)")
    v.add_argument("--motion", help="for 'emg': the motion (.c3d, .trc, .mot, .sto, .csv)")
    v.add_argument("--horizon", choices=("frame", "trial"), default="frame",
                   help="for 'emg': recruit frame by frame (default, as the original study) "
                        "or the whole recording with activation dynamics")
    _model_options(v)
    v.set_defaults(func=cmd_validate)
    from hand_elbow.studies.cli import add_study_parser

    add_study_parser(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    p = parser()
    args = p.parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, FileNotFoundError) as exc:
        if args.debug:
            traceback.print_exc()
        print(f"hand-elbow {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except Exception as exc:  # an internal error: exit 1
        if args.debug:
            traceback.print_exc()
        print(f"hand-elbow {args.command}: internal error: {type(exc).__name__}: {exc} "
              "(run with --debug for the traceback)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
