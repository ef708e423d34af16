"""Measured EMG against the model: the model's signal under each electrode, the channel by
channel comparison of active periods, and ``run_emg``, the whole comparison of one recording.

As in the EMG study of Melzner 2022 (doctoral thesis, Regensburg): the motion is replayed with
polynomial recruitment (power 5, simple muscles) at 40 frames per second; the model signal of
a channel is the maximum activation over the model muscles under its electrode (the thesis's
Table B.1, ``datasets/emg_envelopes.csv``, mapped to this model's groups in
``datasets/emg_envelopes_model.csv``); only channels whose measured maximum exceeds 15 % MVC in
at least half of the movements count; on-/off-set differences and weighted kappa measure the
agreement (``agreement``).

Units: time in s, rates in Hz, envelopes as fractions of MVC (EMG) or activation (model, 0-1).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import hand_elbow as he
from hand_elbow import datasets
from hand_elbow.formats.atomic import save_png
from hand_elbow.signals import resample
from hand_elbow.validation.emg.agreement import kappa_label, onset_differences, weighted_kappa
from hand_elbow.validation.emg.onsets import Periods, active_mask, detect_onsets
from hand_elbow.validation.emg.processing import BASELINE_S, WINDOW_S, process_channels
from hand_elbow.validation.emg.reader import read_emg

MAPPING_FILE = "emg_envelopes_model.csv"
MODEL_RATE_HZ = 40.0  # frames per second of the model signal in the original study
MODEL_MIN_LEVEL = 0.01  # model activations below 1 % are rest (solver zeros are ~1e-14)
ACTIVITY_THRESHOLD = 0.15  # a channel counts if its maximum exceeds 15 % MVC ...
MOVEMENT_FRACTION = 0.5  # ... in at least half of the movements (Melzner 2022)
RECRUITMENT_POWER = 5.0  # polynomial recruitment criterion of the original study


def model_envelopes(results_time: np.ndarray, activation: np.ndarray, muscles: list[str],
                    muscle_groups: dict[str, list[str]]) -> dict[str, np.ndarray]:
    """The model's signal of each EMG channel: at each frame, the maximum activation over the
    elements of the groups mapped to that channel (``datasets/emg_envelopes_model.csv``).

    results_time: (T,) s; activation: (T, len(muscles)) (``Results.activation``); muscles:
    element names (``Results.muscles``); muscle_groups: group -> element names
    (``Model.muscle_groups``). Returns channel -> (T,) activation (0-1)."""
    time = np.asarray(results_time, dtype=float)
    act = np.asarray(activation, dtype=float)
    if act.ndim != 2 or act.shape != (len(time), len(muscles)):
        raise ValueError(f"model_envelopes: activation must be (T, n_muscles) = ({len(time)}, "
                         f"{len(muscles)}), got {act.shape}")
    column = {m: j for j, m in enumerate(muscles)}
    out: dict[str, np.ndarray] = {}
    for row in datasets.rows(MAPPING_FILE):
        channel, groups = row["emg_channel"], row["model_groups"].split()
        missing = [g for g in groups if g not in muscle_groups]
        if missing:
            raise ValueError(f"{MAPPING_FILE}: channel {channel}: group(s) {', '.join(missing)} "
                             "are not in this model's muscle_groups")
        elements = [e for g in groups for e in muscle_groups[g]]
        absent = [e for e in elements if e not in column]
        if absent:
            raise ValueError(f"model_envelopes: channel {channel}: element(s) "
                             f"{', '.join(absent)} are not in muscles")
        out[channel] = act[:, [column[e] for e in elements]].max(axis=1)
    return out


@dataclass
class ChannelComparison:
    """One EMG channel against its model signal. Periods are (on, off) s; differences in s
    (model minus EMG); ``counts``: whether the channel enters the summary (its EMG maximum
    exceeds the activity threshold in at least half of the movements)."""

    channel: str
    counts: bool
    emg_max: float
    n_movements: int
    fraction_movements_active: float
    emg_periods: Periods
    model_periods: Periods
    onset_mae_s: float
    offset_mae_s: float
    n_matched: int
    unmatched_emg: int
    unmatched_model: int
    kappa: float
    kappa_label: str


@dataclass
class EMGComparison:
    """EMG against the model, channel by channel (``compare``); ``plot`` draws it.

    emg_time (T_e,) s and emg (channel -> (T_e,) fraction of MVC); model_time (T_m,) s and
    model (channel -> (T_m,) activation)."""

    channels: dict[str, ChannelComparison]
    emg_time: np.ndarray = field(repr=False)
    emg: dict[str, np.ndarray] = field(repr=False)
    model_time: np.ndarray = field(repr=False)
    model: dict[str, np.ndarray] = field(repr=False)
    activity_threshold: float = ACTIVITY_THRESHOLD
    normalisation: str = "mvc"
    notes: list[str] = field(default_factory=list)

    @property
    def counted(self) -> list[str]:
        return [name for name, c in self.channels.items() if c.counts]

    @property
    def summary(self) -> dict[str, object]:
        """Channels compared and counted; over the counted channels the means of the on-set
        and off-set MAE (s, channels with pairs) and of kappa, with its label."""
        counted = [self.channels[n] for n in self.counted]

        def mean(values: list[float]) -> float:
            finite = [v for v in values if math.isfinite(v)]
            return round(float(np.mean(finite)), 6) if finite else float("nan")

        kappa = mean([c.kappa for c in counted])
        return {"channels": len(self.channels), "counted": len(counted),
                "counted_channels": self.counted,
                "onset_mae_s": mean([c.onset_mae_s for c in counted]),
                "offset_mae_s": mean([c.offset_mae_s for c in counted]),
                "kappa_mean": kappa, "kappa_label": kappa_label(kappa),
                "activity_threshold": self.activity_threshold,
                "normalisation": self.normalisation}

    def table(self) -> str:
        """The comparison as fixed-width text, one line per channel."""
        lines = [f"{'channel':7} {'counts':6} {'max':>5} {'EMG':>4} {'model':>5} "
                 f"{'on MAE s':>8} {'off MAE s':>9} {'kappa':>6}  label", "-" * 72]
        for c in self.channels.values():
            lines.append(f"{c.channel:7} {'yes' if c.counts else 'no':6} {c.emg_max:5.2f} "
                         f"{len(c.emg_periods):4d} {len(c.model_periods):5d} "
                         f"{c.onset_mae_s:8.3f} {c.offset_mae_s:9.3f} {c.kappa:6.2f}  "
                         f"{c.kappa_label}")
        return "\n".join(lines)

    def plot(self, path: str | Path) -> Path:
        """Draw EMG (fraction of MVC) and model (activation) envelopes per channel, EMG
        periods shaded in the upper half of each panel and model periods in the lower half;
        written to a temporary file and moved into place. Returns ``path``."""
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        path = Path(path)
        names = list(self.channels)
        fig, axes = plt.subplots(max(1, len(names)), 1, sharex=True, squeeze=False,
                                 figsize=(10, 1.0 + 1.6 * max(1, len(names))))
        try:
            for ax, name in zip(axes[:, 0], names, strict=False):
                c = self.channels[name]
                ax.plot(self.emg_time, self.emg[name], color="tab:blue", lw=0.8, label="EMG")
                ax.plot(self.model_time, self.model[name], color="tab:orange", lw=1.2,
                        label="model")
                for on, off in c.emg_periods:
                    ax.axvspan(on, off, ymin=0.5, ymax=1.0, color="tab:blue", alpha=0.12, lw=0)
                for on, off in c.model_periods:
                    ax.axvspan(on, off, ymin=0.0, ymax=0.5, color="tab:orange", alpha=0.15,
                               lw=0)
                ax.axhline(self.activity_threshold, color="grey", lw=0.6, ls=":")
                ax.set_ylabel(name)
                ax.set_title(f"{name}: kappa {c.kappa:.2f} ({c.kappa_label}), on-set MAE "
                             f"{c.onset_mae_s:.3f} s, off-set MAE {c.offset_mae_s:.3f} s"
                             + ("" if c.counts else " - not counted"), fontsize=8)
            axes[0, 0].legend(loc="upper right", fontsize=7)
            axes[-1, 0].set_xlabel("time (s)")
            unit = "fraction of MVC" if self.normalisation == "mvc" else \
                "fraction of channel maximum"
            fig.suptitle(f"EMG ({unit}) and model activation; shaded: active periods "
                         "(EMG upper, model lower)", fontsize=9)
            fig.tight_layout()
            save_png(fig, path)
        finally:
            plt.close(fig)
        return path


def compare(emg_time: np.ndarray, emg_channels: dict[str, np.ndarray], model_time: np.ndarray,
            model_envelopes: dict[str, np.ndarray],
            activity_threshold: float = ACTIVITY_THRESHOLD,
            movements: Sequence[tuple[float, float]] | None = None,
            normalisation: str = "mvc",
            model_min_level: float = MODEL_MIN_LEVEL) -> EMGComparison:
    """Compare processed EMG (channel -> (T_e,) fraction of MVC at ``emg_time`` s) with the
    model's envelopes (channel -> (T_m,) at ``model_time`` s), for the channels in both.

    Per channel: active periods of both (``detect_onsets``; model segments below
    ``model_min_level`` activation are rest whatever the relative threshold, so that a muscle
    the model leaves at numerical zero has no active period); on-/off-set differences with the
    EMG as reference (``onset_differences``); weighted kappa of the active labels on the EMG's
    samples inside the time span both cover. Whether a channel counts: "only channels whose
    measured maximum exceeds 15 % MVC in at least 50 % of the movements count"; here the
    movements are ``movements`` ((start, end) s) if given, else the channel's own detected
    EMG active periods (the recording split into movements by its bursts), and the maximum is
    the EMG envelope's within each movement; a channel without movements does not count.
    ``normalisation`` is recorded in the result (see ``EMGRecording``)."""
    t_e = np.asarray(emg_time, dtype=float)
    t_m = np.asarray(model_time, dtype=float)
    for name, t in (("emg_time", t_e), ("model_time", t_m)):
        if t.ndim != 1 or len(t) < 3 or np.any(np.diff(t) <= 0):
            raise ValueError(f"compare: {name} must be 1-D, strictly increasing, >= 3 samples")
    names = [c for c in emg_channels if c in model_envelopes]
    if not names:
        raise ValueError(f"compare: no channel in both the EMG ({', '.join(emg_channels)}) and "
                         f"the model envelopes ({', '.join(model_envelopes)})")
    rate_e = (len(t_e) - 1) / (t_e[-1] - t_e[0])
    rate_m = (len(t_m) - 1) / (t_m[-1] - t_m[0])
    common = t_e[(t_e >= max(t_e[0], t_m[0])) & (t_e <= min(t_e[-1], t_m[-1]))]
    if len(common) < 2:
        raise ValueError(f"compare: the EMG ({t_e[0]:g}..{t_e[-1]:g} s) and the model "
                         f"({t_m[0]:g}..{t_m[-1]:g} s) do not overlap in time")
    emg, model, out = {}, {}, {}
    for name in names:
        e = np.asarray(emg_channels[name], dtype=float)
        m = np.asarray(model_envelopes[name], dtype=float)
        if e.shape != t_e.shape or m.shape != t_m.shape:
            raise ValueError(f"compare: channel {name}: EMG {e.shape} / model {m.shape} do not "
                             f"match their times {t_e.shape} / {t_m.shape}")
        emg[name], model[name] = e, m
        p_e = detect_onsets(e, rate_e, start_s=float(t_e[0]))
        p_m = detect_onsets(m, rate_m, start_s=float(t_m[0]), min_level=model_min_level)
        windows = list(movements) if movements is not None else p_e
        peaks = [float(e[(t_e >= a) & (t_e <= b)].max()) for a, b in windows
                 if np.any((t_e >= a) & (t_e <= b))]
        above = float(np.mean([p > activity_threshold for p in peaks])) if peaks else 0.0
        diff = onset_differences(p_e, p_m)
        kappa = weighted_kappa(active_mask(p_e, common).astype(int),
                               active_mask(p_m, common).astype(int), categories=[0, 1])
        out[name] = ChannelComparison(
            channel=name, counts=bool(peaks) and above >= MOVEMENT_FRACTION,
            emg_max=float(e.max()), n_movements=len(peaks), fraction_movements_active=above,
            emg_periods=p_e, model_periods=p_m, onset_mae_s=diff["onset_mae_s"],
            offset_mae_s=diff["offset_mae_s"], n_matched=diff["n_matched"],
            unmatched_emg=diff["unmatched_reference"],
            unmatched_model=diff["unmatched_candidate"], kappa=kappa,
            kappa_label=kappa_label(kappa))
    source = "given" if movements is not None else "the EMG bursts of each channel"
    notes = [f"movements: {source}; "
             f"a channel counts if its EMG exceeds {activity_threshold:g} in at least "
             f"{MOVEMENT_FRACTION:.0%} of them"]
    if normalisation != "mvc":
        notes.append("EMG normalised by each channel's maximum, not by MVC")
    return EMGComparison(channels=out, emg_time=t_e, emg=emg, model_time=t_m, model=model,
                         activity_threshold=activity_threshold, normalisation=normalisation,
                         notes=notes)


def _motion_at_rate(motion: he.Motion, rate_hz: float, path: str | Path) -> he.Motion:
    """``motion`` on a uniform grid of ``rate_hz`` frames per second from its first frame:
    angles, effective gravity and marker RMS interpolated linearly (``signals.resample``),
    each frame's flag taken from the first source frame at or after it."""
    if not rate_hz > 0:
        raise ValueError(f"run_emg: model_rate_hz={rate_hz} must be > 0 or None")
    grid = np.arange(motion.time[0], motion.time[-1] + 1e-9, 1.0 / rate_hz)
    if len(grid) < 3:
        raise ValueError(f"{path}: {motion.time[-1] - motion.time[0]:g} s of motion is under "
                         f"3 frames at {rate_hz:g} Hz")

    def at_grid(values: np.ndarray | None) -> np.ndarray | None:
        return None if values is None else resample(motion.time, values, grid)

    flagged = None if motion.flagged is None else np.asarray(motion.flagged)[
        np.clip(np.searchsorted(motion.time, grid), 0, len(motion.time) - 1)]
    return he.Motion(time=grid, q=resample(motion.time, motion.q, grid), dofs=motion.dofs,
                     marker_rms=at_grid(motion.marker_rms), flagged=flagged,
                     gravity=at_grid(motion.gravity))


def run_emg(model: he.Model, emg_path: str | Path, motion_path: str | Path,
            recruitment_power: float = RECRUITMENT_POWER, *,
            model_rate_hz: float | None = MODEL_RATE_HZ, baseline_s: float = BASELINE_S,
            window_s: float = WINDOW_S,
            activity_threshold: float = ACTIVITY_THRESHOLD,
            horizon: str = "frame") -> EMGComparison:
    """The whole comparison for one recording: read the EMG (``read_emg``) and the motion
    (``he.Motion.from_file``; joint angles, or markers through inverse kinematics), replay it
    with polynomial recruitment of ``recruitment_power`` (simple muscles), build the model
    envelopes, process the EMG (``process_channels``; by MVC, or by each channel's envelope
    maximum when the file gives no MVC) and ``compare``.

    model_rate_hz: the motion is resampled (linear interpolation of the angles, and of the
    effective gravity and marker RMS when present) to this many frames per second before the
    replay, 40 as in the original study; None replays at the motion's own rate. The EMG and
    motion times must be on one clock (time 0 the same instant).

    horizon: ``"frame"`` (static optimization, as the original study) or ``"trial"`` (the
    whole recording as one QP with first-order activation dynamics, the default time
    constants: ``he.Recruitment``), which limits how fast the model's activations can rise and
    fall, and so moves its on- and off-sets."""
    recording = read_emg(emg_path)
    motion = he.Motion.from_file(motion_path, model=model)
    if model_rate_hz is not None:
        motion = _motion_at_rate(motion, model_rate_hz, motion_path)
    results = he.replay(model, motion, recruitment=he.Recruitment(
        criterion="polynomial", power=recruitment_power, horizon=horizon))
    envelopes = model_envelopes(results.time, results.activation, results.muscles,
                                model.muscle_groups)
    emg = process_channels(recording.channels, recording.rate_hz, recording.mvc, baseline_s,
                           window_s)
    return compare(recording.time, emg, results.time, envelopes,
                   activity_threshold=activity_threshold,
                   normalisation=recording.normalisation)
