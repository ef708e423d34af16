"""Benchmark: whole-trial recruitment with activation dynamics (``Recruitment(horizon="trial")``)
against frame-wise static optimization.

1. Speed, one BLAS thread (``hand_elbow.tools.benchmark.one_thread``): the WRAP-SINGLE model on
   the recruitment benchmark's smooth synthetic motion (``motion_frames``, 100 Hz), quadratic
   criterion; for each trial length, inverse dynamics + frame-wise DAQP and inverse dynamics +
   the trial solve (the banded interior point; also in windows, and by OSQP with Clarabel
   where OSQP is not certified, when asked), measured side by side.
2. Effect: a bundled task (``datasets/examples/task<N>.mot``, a segment) replayed frame-wise and
   with the trial horizon: the largest frame-to-frame activation change, and the on-/off-sets
   the EMG comparison's detection finds in the model's channel signals
   (``hand_elbow.validation.emg``: ``model_envelopes``, ``detect_onsets``,
   ``onset_differences``), with a figure.

Run: ``python benchmarks/trial_recruitment.py --out DIR [--frames 1000] [--task 7]
[--task-frames 200] [--window 50] [--osqp-frames 200] [--repeat 2]``; writes
``DIR/trial_recruitment.json`` and ``DIR/trial_recruitment.png``.
"""

from __future__ import annotations

import argparse
import datetime
import json
import sys
import time
import warnings
from pathlib import Path

import numpy as np

import hand_elbow as he
from hand_elbow.datasets import DATA_DIR
from hand_elbow.formats.atomic import save_png, write_text
from hand_elbow.recruitment import Recruitment, RecruitmentSolver, TrialSolver
from hand_elbow.recruitment.problem import build_frame
from hand_elbow.tools.benchmark import machine, one_thread
from hand_elbow.tools.smooth_motion import motion_frames
from hand_elbow.validation.emg.agreement import onset_differences
from hand_elbow.validation.emg.comparison import MODEL_MIN_LEVEL, model_envelopes
from hand_elbow.validation.emg.onsets import detect_onsets

RATE_HZ = 100.0


@one_thread
def speed(model: he.Model, n_frames: int, window: int = 0, osqp: bool = False,
          repeat: int = 2) -> dict[str, object]:
    """Seconds and frames/s of ID + frame-wise DAQP and ID + the trial solve (the default
    banded interior point) on ``n_frames`` of the synthetic motion (quadratic criterion);
    with ``window`` also the trial solved in windows of that many frames
    (``Recruitment.window_frames``), with ``osqp`` also by OSQP (Clarabel where OSQP's answer
    is not certified). Each case is run ``repeat`` times, each with a new solver, and the
    best time counts (``seconds_each`` has them all): on this benchmark's VM the first touch
    of fresh memory is slow, and a lab replaying many trials in one process pays it once."""
    frames = motion_frames(model, n_frames, RATE_HZ)
    time_s = np.arange(n_frames) / RATE_HZ
    rec = Recruitment()
    each = []
    for _ in range(repeat):
        solver = RecruitmentSolver(model, rec)
        start = time.perf_counter()
        for k, (q, qd, qdd) in enumerate(frames):
            solver.solve(build_frame(model, solver.dynamics, rec, q, qd, qdd, frame_index=k),
                         k, warn=False)
        each.append(time.perf_counter() - start)
    out: dict[str, object] = {
        "frames": n_frames, "repeat": repeat,
        "framewise_daqp": {"seconds": min(each), "seconds_each": each,
                           "frames_per_s": n_frames / min(each)}}
    variants = [("trial", 0, "banded")]
    if window:
        variants.append(("trial_windows", window, "banded"))
    if osqp:
        variants.append(("trial_osqp", 0, "osqp"))
    for key, frames_per_window, trial_solver in variants:
        rec_t = Recruitment(horizon="trial", window_frames=frames_per_window,
                            trial_solver=trial_solver)
        runs = []
        for _ in range(repeat):
            trial = TrialSolver(model, rec_t)
            start = time.perf_counter()
            problems = [build_frame(model, trial.frame.dynamics, rec_t, q, qd, qdd,
                                    frame_index=k) for k, (q, qd, qdd) in enumerate(frames)]
            built = time.perf_counter() - start
            solution = trial.solve(problems, time_s)
            runs.append((time.perf_counter() - start, built, solution))
        total, built, solution = min(runs, key=lambda r: r[0])
        out[key] = {"window_frames": frames_per_window, "trial_solver": trial_solver,
                    "seconds": total, "seconds_each": [r[0] for r in runs],
                    "frames_per_s": n_frames / total, "inverse_dynamics_s": built,
                    "solve_s": solution.seconds, "answered_by": solution.solver,
                    "qp_objective": _finite(solution.qp_objective),
                    "solver_iterations": solution.solver_iterations,
                    "kkt": _finite(solution.kkt), "objective": _finite(solution.objective),
                    "statuses": {s: sum(f.status == s for f in solution.frames)
                                 for s in sorted({f.status for f in solution.frames})}}
        print(f"{n_frames:5d} frames: frame-wise DAQP {n_frames / min(each):8.1f} frames/s; "
              f"{key} (window {frames_per_window or 'none'}, {trial_solver}) "
              f"{n_frames / total:8.1f} frames/s (answered by {solution.solver}, "
              f"{solution.solver_iterations} solver iterations, objective "
              f"{solution.objective:.6g})", flush=True)
    return out


def _finite(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None


def effect(model: he.Model, task: int, n_frames: int, start: int
           ) -> tuple[dict[str, object], dict[str, object]]:
    """Frame-wise against trial replay of a bundled task's segment: jumps and on/off-sets.
    Returns (the JSON part, the arrays for the figure)."""
    motion = he.Motion.from_file(DATA_DIR / "examples" / f"task{task}.mot")
    cut = slice(start, start + n_frames)
    motion = he.Motion(time=motion.time[cut], q=motion.q[cut], dofs=motion.dofs)
    rec = Recruitment(horizon="trial")
    runs = {"frame": he.replay(model, motion), "trial": he.replay(model, motion,
                                                                   recruitment=rec)}
    rate = 1.0 / float(np.mean(np.diff(motion.time)))
    out: dict[str, object] = {"task": task, "start_frame": start, "frames": len(motion.time),
                              "rate_hz": rate, "criterion": rec.criterion,
                              "activation_time_constants_s": list(
                                  rec.activation_time_constants_s)}
    envelopes = {}
    for label, results in runs.items():
        jumps = np.abs(np.diff(results.activation, axis=0))
        k, j = np.unravel_index(int(np.argmax(jumps)), jumps.shape)
        envelopes[label] = model_envelopes(results.time, results.activation, results.muscles,
                                           model.muscle_groups)
        out[label] = {"largest_jump": float(jumps[k, j]), "largest_jump_muscle":
                      results.muscles[j], "largest_jump_time_s": float(results.time[k]),
                      "criterion_sum": float(np.sum(results.activation ** 2))}
    channels = {}
    for channel in envelopes["frame"]:
        periods = {label: detect_onsets(envelopes[label][channel], rate,
                                        start_s=float(motion.time[0]),
                                        min_level=MODEL_MIN_LEVEL) for label in runs}
        diff = onset_differences(periods["frame"], periods["trial"])
        channels[channel] = {"frame_periods_s": periods["frame"],
                             "trial_periods_s": periods["trial"],
                             "onset_shift_s": diff["onset_differences_s"],
                             "offset_shift_s": diff["offset_differences_s"],
                             "unmatched_frame": diff["unmatched_reference"],
                             "unmatched_trial": diff["unmatched_candidate"]}
    out["channels"] = channels
    shifts_on = [s for c in channels.values() for s in c["onset_shift_s"]]
    shifts_off = [s for c in channels.values() for s in c["offset_shift_s"]]
    out["onset_shift_mean_abs_s"] = float(np.mean(np.abs(shifts_on))) if shifts_on else None
    out["offset_shift_mean_abs_s"] = float(np.mean(np.abs(shifts_off))) if shifts_off else None
    worst = str(out["frame"]["largest_jump_muscle"])  # type: ignore[index]
    arrays = {"time": motion.time, "muscle": worst,
              "activation": {label: r.activation[:, r.muscles.index(worst)]
                             for label, r in runs.items()},
              "envelopes": envelopes, "channels": channels}
    return out, arrays


def figure(arrays: dict[str, object], path: Path) -> Path:
    """The muscle with the largest frame-wise jump, both horizons; the channel signals with
    their detected active periods."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = np.asarray(arrays["time"])
    channels = [c for c, v in arrays["channels"].items()  # type: ignore[union-attr]
                if v["frame_periods_s"] or v["trial_periods_s"]][:4]
    fig, axes = plt.subplots(1 + len(channels), 1, figsize=(8, 2.2 * (1 + len(channels))),
                             sharex=True, squeeze=False)
    ax = axes[0, 0]
    for label, style in (("frame", "-"), ("trial", "--")):
        ax.plot(t, arrays["activation"][label], style,  # type: ignore[index]
                label=f"{label} horizon")
    ax.set_ylabel(f"{arrays['muscle']} activation")
    ax.legend(loc="upper right", fontsize=8)
    for row, channel in enumerate(channels, start=1):
        ax = axes[row, 0]
        for label, style, colour in (("frame", "-", "C0"), ("trial", "--", "C1")):
            ax.plot(t, arrays["envelopes"][label][channel], style,  # type: ignore[index]
                    color=colour, label=label)
            for on, off in arrays["channels"][channel][f"{label}_periods_s"]:  # type: ignore
                ax.axvspan(on, off, color=colour, alpha=0.12)
        ax.set_ylabel(f"{channel}\nmodel signal")
    axes[-1, 0].set_xlabel("time (s)")
    fig.suptitle("frame-wise vs whole-trial recruitment (shaded: detected active periods)",
                 fontsize=9)
    fig.tight_layout()
    save_png(fig, path)
    plt.close(fig)
    return path


def run(out: str | Path, frames: list[int] | None = None, task: int = 7,
        task_frames: int = 200, start: int = 0, window: int = 0, osqp_frames: int = 0,
        repeat: int = 2) -> dict[str, object]:
    """The whole benchmark (module docstring); writes ``out/trial_recruitment.json`` and
    ``.png`` and returns the record (JSON-able, with ``machine``)."""
    out = Path(out)
    if not out.is_dir():
        raise ValueError(f"--out {out}: not a folder")
    frames = frames or [1000]
    warnings.simplefilter("ignore")
    model = he.build()
    record: dict[str, object] = {
        "benchmark": "trial_recruitment", "machine": machine(),
        "date": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "command": "python benchmarks/trial_recruitment.py " + " ".join(sys.argv[1:]),
        "model": {"config": model.config.name, "muscles": len(model.muscles),
                  "dofs": len(model.dofs)}}
    record["speed"] = [speed(model, n, window, n <= osqp_frames, repeat) for n in frames]
    result, arrays = effect(model, task, task_frames, start)
    record["effect"] = result
    figure(arrays, out / "trial_recruitment.png")
    write_text(out / "trial_recruitment.json", json.dumps(record, indent=1) + "\n")
    print(f"largest frame-to-frame activation change: frame-wise "
          f"{result['frame']['largest_jump']:.3f}, trial "  # type: ignore[index]
          f"{result['trial']['largest_jump']:.3f}; on-set shift "  # type: ignore[index]
          f"{result['onset_shift_mean_abs_s']}, off-set shift "
          f"{result['offset_shift_mean_abs_s']} s (mean absolute)")
    print(f"wrote {out / 'trial_recruitment.json'}, {out / 'trial_recruitment.png'}")
    return record


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--frames", type=int, nargs="+", default=[1000],
                   help="trial lengths of the speed runs (default 1000)")
    p.add_argument("--task", type=int, default=7, help="bundled task (1-7, default 7)")
    p.add_argument("--task-frames", type=int, default=200, help="segment length (frames)")
    p.add_argument("--start", type=int, default=0, help="segment's first frame")
    p.add_argument("--window", type=int, default=0,
                   help="also time the trial solved in windows of this many frames")
    p.add_argument("--osqp-frames", type=int, default=0,
                   help="also time trial_solver='osqp' on the trials of at most this many "
                        "frames (slow: Clarabel answers what OSQP does not certify)")
    p.add_argument("--repeat", type=int, default=2,
                   help="runs of each timed case, the best counts (default 2)")
    args = p.parse_args(argv)
    try:
        if args.repeat < 1:
            raise ValueError(f"--repeat {args.repeat}: at least 1")
        run(args.out, args.frames, args.task, args.task_frames, args.start, args.window,
            args.osqp_frames, args.repeat)
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
