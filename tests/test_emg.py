"""The EMG comparison (``hand_elbow.validation.emg``): EMG processing, PELT on-/off-set
detection, agreement metrics, EMG files, model envelopes and the end-to-end run.

Independent checks: PELT against an exhaustive dynamic programme and against ``ruptures``;
weighted kappa against hand computations of Cohen's (1968) definition; on-/off-sets against
the known bursts of synthetic EMG."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest
import ruptures
from scipy.signal import butter, sosfiltfilt

import hand_elbow as he
from hand_elbow import datasets
from hand_elbow.validation import emg
from hand_elbow.validation.emg import onsets

EMG_RATE = 1100.0
EXAMPLES = Path(__file__).resolve().parents[1] / "datasets" / "examples"


@pytest.fixture(scope="module")
def model() -> he.Model:
    return he.build()


def synthetic_emg(rng: np.random.Generator, duration_s: float,
                  periods: list[tuple[float, float]], level: float, rest: float = 0.02,
                  ramp_s: float = 0.04, offset: float = 0.1) -> tuple[np.ndarray, np.ndarray]:
    """Raw EMG at 1.1 kHz: band-limited (20-450 Hz) noise of unit RMS times an amplitude that
    is ``rest`` at rest and ``level`` in ``periods``, with linear amplitude ramps of
    ``ramp_s`` centred on each on-/off-set, plus a DC ``offset``."""
    n = int(round(duration_s * EMG_RATE))
    t = np.arange(n) / EMG_RATE
    noise = sosfiltfilt(butter(4, [20, 450], btype="band", fs=EMG_RATE, output="sos"),
                        rng.normal(size=n))
    noise /= noise.std()
    amplitude = np.full(n, rest)
    for on, off in periods:
        up = np.clip((t - on) / ramp_s + 0.5, 0, 1)
        down = np.clip((off - t) / ramp_s + 0.5, 0, 1)
        amplitude = np.maximum(amplitude, rest + (level - rest) * np.minimum(up, down))
    return t, noise * amplitude + offset


def assert_periods_close(found, expected, tol_s: float) -> None:
    assert len(found) == len(expected), (found, expected)
    for (on, off), (on_true, off_true) in zip(found, expected, strict=True):
        assert abs(on - on_true) <= tol_s, (on, on_true)
        assert abs(off - off_true) <= tol_s, (off, off_true)


# ------------------------------------------------------------------------------ processing


def test_process_emg_removes_offset_takes_centred_rms_and_normalises_by_mvc():
    x = np.array([1.0, 3.0, -1.0, 2.0, 5.0, 0.0, 4.0])
    # 100 Hz: baseline 0.02 s = the first 2 samples (mean 2); window 0.03 s = 3 samples
    centred = x - 2.0
    expected = []
    for i in range(len(x)):
        window = centred[max(0, i - 1): i + 2]
        expected.append(math.sqrt(np.mean(window ** 2)) / 0.5)
    out = emg.process_emg(x, 100.0, 0.5, baseline_s=0.02, window_s=0.03)
    assert out.shape == x.shape
    np.testing.assert_allclose(out, expected, rtol=1e-12)
    two = emg.process_emg(np.column_stack([x, 3 * x]), 100.0, np.array([0.5, 1.5]),
                          baseline_s=0.02, window_s=0.03)
    np.testing.assert_allclose(two, np.column_stack([expected, expected]), rtol=1e-12)


def test_process_emg_window_is_50_ms_at_1100_hz():
    x = np.zeros(1101)
    x[550] = 1.0  # one unit sample: the envelope is non-zero exactly where the window sees it
    out = emg.process_emg(x, EMG_RATE, 1.0, baseline_s=0.0)
    assert np.count_nonzero(out) == 55  # 55 samples = 50 ms
    np.testing.assert_allclose(out[550], math.sqrt(1 / 55))


def test_process_channels_normalises_by_mvc_or_by_each_channel_maximum():
    x = np.array([1.0, 3.0, -1.0, 2.0, 5.0, 0.0, 4.0])
    channels = {"FCR": x, "ECU": 2 * x}
    by_mvc = emg.process_channels(channels, 100.0, {"FCR": 0.5, "ECU": 4.0}, baseline_s=0.02,
                                  window_s=0.03)
    # the hand-computed envelope of x (previous test) scaled by 1 / 0.5 and 2 / 4
    rms = np.array([math.sqrt(np.mean((x[max(0, i - 1): i + 2] - 2.0) ** 2))
                    for i in range(len(x))])
    np.testing.assert_allclose(by_mvc["FCR"], rms / 0.5, rtol=1e-12)
    np.testing.assert_allclose(by_mvc["ECU"], rms / 2.0, rtol=1e-12)
    by_max = emg.process_channels(channels, 100.0, None, baseline_s=0.02, window_s=0.03)
    for name in channels:
        np.testing.assert_allclose(by_max[name], rms / rms.max(), rtol=1e-12)
    with pytest.raises(ValueError, match="no MVC for channel"):
        emg.process_channels(channels, 100.0, {"FCR": 0.5})


def test_process_emg_rejects_bad_mvc():
    with pytest.raises(ValueError, match="mvc"):
        emg.process_emg(np.ones((100, 2)), 100.0, np.array([1.0, 0.0]))
    with pytest.raises(ValueError, match="mvc"):
        emg.process_emg(np.ones((100, 2)), 100.0, np.array([1.0, 2.0, 3.0]))


# ------------------------------------------------------------------------------------ PELT


def optimal_partitioning(x: np.ndarray, penalty: float) -> list[int]:
    """Exhaustive dynamic programme (Jackson et al. 2005) for the same objective as PELT."""
    n = len(x)
    s1 = np.concatenate([[0.0], np.cumsum(x)])
    s2 = np.concatenate([[0.0], np.cumsum(x * x)])
    best, last = [-penalty] + [math.inf] * n, [0] * (n + 1)
    for t in range(1, n + 1):
        for s in range(t):
            cost = s2[t] - s2[s] - (s1[t] - s1[s]) ** 2 / (t - s)
            if best[s] + cost + penalty < best[t]:
                best[t], last[t] = best[s] + cost + penalty, s
    changes, t = [], n
    while t > 0:
        t = last[t]
        if t > 0:
            changes.append(t)
    return changes[::-1]


def ruptures_pelt(x: np.ndarray, penalty: float) -> list[int]:
    """The same objective solved by ``ruptures`` (its PELT with the l2 cost, every sample a
    candidate); change points without the final ``len(x)``."""
    return ruptures.Pelt(model="l2", min_size=1, jump=1).fit(np.asarray(x)).predict(
        pen=penalty)[:-1]


@pytest.mark.parametrize("solver", [emg.pelt, ruptures_pelt], ids=["own", "ruptures"])
def test_pelt_finds_the_optimal_segmentation(solver):
    rng = np.random.default_rng(3)
    for _ in range(8):
        means = rng.normal(0.0, 3.0, rng.integers(3, 8))
        x = np.repeat(means, rng.integers(3, 20, len(means))) + rng.normal(size=1)[0]
        x = x + rng.normal(size=len(x))
        penalty = 2 * math.log(len(x))
        assert solver(x, penalty) == optimal_partitioning(x, penalty)


@pytest.mark.parametrize("solver", [emg.pelt, ruptures_pelt], ids=["own", "ruptures"])
def test_pelt_recovers_clear_changes(solver):
    rng = np.random.default_rng(4)
    x = np.repeat([0.0, 5.0, -3.0, 2.0], [50, 30, 40, 60]) + rng.normal(size=180)
    assert solver(x, 2 * math.log(180)) == [50, 80, 120]


def test_pelt_agrees_with_ruptures_on_longer_signals():
    rng = np.random.default_rng(9)
    for n_changes, penalty in ((0, 2 * math.log(200)), (3, 25.0), (12, 2 * math.log(200))):
        x = np.repeat(rng.normal(0.0, 2.0, n_changes + 1),
                      rng.multinomial(200 - (n_changes + 1), np.full(n_changes + 1,
                                                                      1 / (n_changes + 1))) + 1)
        x = x + rng.normal(size=len(x))
        assert emg.pelt(x, penalty) == ruptures_pelt(x, penalty)


def test_detect_onsets_gives_the_same_periods_with_ruptures(monkeypatch):
    periods = [(0.5, 1.2), (1.6, 2.4)]
    t, raw = synthetic_emg(np.random.default_rng(10), 3.0, periods, level=0.5)
    envelope = emg.process_emg(raw, EMG_RATE, 1.0)
    own = emg.detect_onsets(envelope, EMG_RATE)
    assert_periods_close(own, periods, 0.020)
    calls = []

    def library(x: np.ndarray, penalty: float) -> list[int]:
        calls.append(len(x))
        return ruptures_pelt(x, penalty)

    monkeypatch.setattr(onsets, "pelt", library)
    assert emg.detect_onsets(envelope, EMG_RATE) == own and calls == [550]  # 3 s in 6-blocks


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_detect_onsets_recovers_emg_bursts_within_20_ms(seed):
    periods = [(1.0, 2.0), (3.2, 3.9), (5.05, 6.6)]
    t, raw = synthetic_emg(np.random.default_rng(seed), 8.0, periods, level=0.5)
    envelope = emg.process_emg(raw, EMG_RATE, 1.0)
    assert_periods_close(emg.detect_onsets(envelope, EMG_RATE), periods, 0.020)


def test_detect_onsets_recovers_a_smooth_40_hz_envelope_within_20_ms():
    rng = np.random.default_rng(5)
    rate, edge = 40.0, 0.2  # raised-cosine edges of 0.2 s; on-/off-set at their middle
    t = np.arange(0.0, 10.0, 1 / rate)
    periods = [(0.913, 2.271), (3.548, 4.419), (6.02, 8.337)]

    def rise(u):
        return 0.5 - 0.5 * np.cos(np.pi * np.clip(u, 0, 1))

    y = np.full(len(t), 0.01)
    for on, off in periods:
        y = np.maximum(y, 0.01 + 0.59 * np.minimum(rise((t - on) / edge + 0.5),
                                                    rise((off - t) / edge + 0.5)))
    y += rng.normal(0.0, 0.002, len(t))
    assert_periods_close(emg.detect_onsets(y, rate), periods, 0.020)
    shifted = emg.detect_onsets(y, rate, start_s=10.0)
    assert_periods_close(shifted, [(a + 10, b + 10) for a, b in periods], 0.020)


def test_detect_onsets_places_on_and_off_sets_between_frames():
    rate = 40.0  # frames 25 ms apart; linear edges of 0.1 s, on-/off-set at their middle
    t = np.arange(0.0, 5.0, 1 / rate)
    for on, off in [(1.013, 2.537), (0.99, 3.21)]:
        y = 0.05 + 0.8 * np.clip(np.minimum((t - on) / 0.1 + 0.5, (off - t) / 0.1 + 0.5), 0, 1)
        assert_periods_close(emg.detect_onsets(y, rate), [(on, off)], 0.002)


def test_detect_onsets_drops_short_activity_and_bridges_short_rests():
    rate = 40.0
    y = np.zeros(400)
    y[40] = 1.0  # one frame (25 ms) of activity: shorter than 50 ms
    y[100:160] = 1.0
    y[161:220] = 1.0  # a one-frame rest inside a burst
    found = emg.detect_onsets(y, rate, min_duration_s=0.05)
    assert len(found) == 1
    assert abs(found[0][0] - 100 / rate) <= 0.025 and abs(found[0][1] - 220 / rate) <= 0.025
    assert len(emg.detect_onsets(y, rate, min_duration_s=0.0)) == 3
    assert emg.detect_onsets(np.full(400, 0.3), rate) == []


def test_active_mask_marks_times_inside_the_periods():
    time = np.arange(0.0, 1.0, 0.1)
    mask = emg.active_mask([(0.15, 0.35), (0.7, 0.8)], time)
    np.testing.assert_array_equal(np.flatnonzero(mask), [2, 3, 7])


# ---------------------------------------------------------------------------------- metrics


def test_onset_differences_pairs_nearest_periods_one_to_one():
    reference = [(1.0, 2.0), (3.0, 4.0), (6.0, 7.0)]
    candidate = [(3.05, 3.9), (1.1, 2.2)]
    d = emg.onset_differences(reference, candidate)
    assert d["pairs"] == [(0, 1), (1, 0)]
    assert d["onset_mae_s"] == pytest.approx((0.1 + 0.05) / 2)
    assert d["offset_mae_s"] == pytest.approx((0.2 + 0.1) / 2)
    assert d["unmatched_reference"] == 1 and d["unmatched_candidate"] == 0
    empty = emg.onset_differences(reference, [])
    assert math.isnan(empty["onset_mae_s"]) and empty["unmatched_reference"] == 3


def test_weighted_kappa_is_one_for_identical_and_near_zero_for_independent_labels():
    rng = np.random.default_rng(6)
    a = rng.integers(0, 2, 20000)
    assert emg.weighted_kappa(a, a) == pytest.approx(1.0)
    assert abs(emg.weighted_kappa(a, rng.integers(0, 2, 20000))) < 0.1
    assert emg.weighted_kappa(a, 1 - a) == pytest.approx(-1.0, abs=1e-3)
    three = rng.integers(0, 3, 20000)
    assert abs(emg.weighted_kappa(three, rng.integers(0, 3, 20000))) < 0.1


def test_weighted_kappa_matches_a_hand_computation():
    # 3 ordered categories; 10 pairs. Observed table (rows a, columns b):
    #   [[2, 1, 0], [1, 2, 1], [0, 1, 2]]; marginals (3, 4, 3) / 10 both ways.
    a = [0, 0, 0, 1, 1, 1, 1, 2, 2, 2]
    b = [0, 0, 1, 0, 1, 1, 2, 1, 2, 2]
    w = np.array([[0, 0.5, 1], [0.5, 0, 0.5], [1, 0.5, 0]])
    observed = np.array([[2, 1, 0], [1, 2, 1], [0, 1, 2]]) / 10
    expected = np.outer([0.3, 0.4, 0.3], [0.3, 0.4, 0.3])
    kappa = 1 - (w * observed).sum() / (w * expected).sum()
    assert emg.weighted_kappa(a, b) == pytest.approx(kappa)
    assert emg.weighted_kappa(a, b, weights="quadratic") == pytest.approx(
        1 - (w ** 2 * observed).sum() / (w ** 2 * expected).sum())
    # two categories: linear, quadratic and unweighted kappa agree
    x, y = [0, 0, 1, 1, 1, 0, 1, 0], [0, 1, 1, 1, 0, 0, 1, 0]
    values = {emg.weighted_kappa(x, y, weights=k) for k in ("linear", "quadratic", "unweighted")}
    assert max(values) - min(values) < 1e-12 and 0 < min(values) < 1
    # observed (rows x, columns y) [[3, 1], [1, 3]] / 8, marginals (1/2, 1/2): kappa 0.5
    assert emg.weighted_kappa(x, y) == pytest.approx(1 - (2 / 8) / 0.5)


def kappa_by_definition(a, b, order, power: int) -> float:
    """Cohen's (1968) weighted kappa summed term by term: weights |rank_i - rank_j|^power over
    the ranks of ``order``."""
    n, rank = len(a), {c: r for r, c in enumerate(order)}
    pa = {c: sum(v == c for v in a) / n for c in order}
    pb = {c: sum(v == c for v in b) / n for c in order}
    observed = sum(abs(rank[u] - rank[v]) ** power for u, v in zip(a, b, strict=True)) / n
    chance = sum(abs(rank[u] - rank[v]) ** power * pa[u] * pb[v] for u in order for v in order)
    return 1 - observed / chance


def test_weighted_kappa_follows_the_order_of_the_categories():
    rng = np.random.default_rng(11)
    a = rng.integers(0, 3, 60)
    b = np.where(rng.random(60) < 0.6, a, rng.integers(0, 3, 60))
    for order in ([0, 1, 2], [1, 0, 2], [2, 0, 1]):
        for weights, power in (("linear", 1), ("quadratic", 2)):
            assert emg.weighted_kappa(a, b, weights=weights, categories=order) == \
                pytest.approx(kappa_by_definition(a.tolist(), b.tolist(), order, power))


def test_weighted_kappa_is_undefined_for_one_category_and_rejects_bad_input():
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # NaN is the documented answer, not a warning
        assert math.isnan(emg.weighted_kappa([0, 0, 0], [0, 0, 0], categories=[0, 1]))
        assert math.isnan(emg.weighted_kappa([1, 1], [1, 1]))
        # one rater never active: no agreement beyond chance
        assert emg.weighted_kappa([0, 1, 1, 0], [0, 0, 0, 0], categories=[0, 1]) == 0.0
    with pytest.raises(ValueError, match="not among categories"):
        emg.weighted_kappa([0, 1, 2], [0, 1, 1], categories=[0, 1])
    with pytest.raises(ValueError, match="allowed: 'linear'"):
        emg.weighted_kappa([0, 1], [0, 1], weights="cubic")
    with pytest.raises(ValueError, match="equal length"):
        emg.weighted_kappa([0, 1], [0, 1, 1])


def test_kappa_labels_follow_landis_and_koch():
    assert [emg.kappa_label(k) for k in (-0.1, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0)] == [
        "poor", "slight", "fair", "moderate", "substantial", "almost perfect",
        "almost perfect"]
    assert emg.kappa_label(float("nan")) == "undefined"


# ------------------------------------------------------------------------------- EMG files


def write_csv(path: Path, header: str, rows: list[str], mvc: str | None = None) -> Path:
    lines = [header, *([mvc] if mvc is not None else []), *rows]
    path.write_text("\n".join(lines) + "\n")
    return path


def rows_at(rate: float, n: int, values: str = "0.1,0.2") -> list[str]:
    return [f"{k / rate:.6f},{values}" for k in range(n)]


def test_read_emg_reads_channels_rate_and_mvc(tmp_path):
    path = write_csv(tmp_path / "rec.csv", "time,FCR,ecu", rows_at(EMG_RATE, 50),
                     "# mvc: FCR=0.31, ECU=0.25")
    time, channels, rate = recording = emg.read_emg(path)
    assert rate == pytest.approx(EMG_RATE, rel=1e-4)
    assert list(channels) == ["FCR", "ECU"] and len(time) == 50
    np.testing.assert_allclose(channels["ECU"], 0.2)
    assert recording.mvc == {"FCR": 0.31, "ECU": 0.25} and recording.normalisation == "mvc"


def test_read_emg_without_mvc_warns_and_says_so(tmp_path):
    path = write_csv(tmp_path / "rec.csv", "time,FCR,ECU", rows_at(EMG_RATE, 50))
    with pytest.warns(UserWarning, match="maximum"):
        recording = emg.read_emg(path)
    assert recording.mvc is None and recording.normalisation == "channel maximum"


BAD_FILES = {
    "no such file": None,
    "unsupported EMG file type": "wrong suffix",
    "empty file": ("", [], None),
    "first column must be 'time'": ("t,FCR", rows_at(100, 5, "1"), None),
    "unknown channel 'BIC'": ("time,FCR,BIC", rows_at(100, 5), None),
    "more than once": ("time,FCR,FCR", rows_at(100, 5), None),
    "no EMG channel": ("time", [f"{k / 100}" for k in range(5)], None),
    "no MVC for ECU": ("time,FCR,ECU", rows_at(100, 5), "# mvc: FCR=0.3"),
    "MVC of FCR is -0.3": ("time,FCR,ECU", rows_at(100, 5), "# mvc: FCR=-0.3, ECU=1"),
    "bad MVC entry": ("time,FCR,ECU", rows_at(100, 5), "# mvc: FCR=0.3, ADM=1, ECU=1"),
    "not a number": ("time,FCR", [*rows_at(100, 4, "1"), "0.04,abc"], None),
    "3 cells": ("time,FCR", [*rows_at(100, 4, "1"), "0.04,1,2"], None),
    "does not increase": ("time,FCR", ["0,1", "0.01,1", "0.01,1", "0.03,1"], None),
    "constant step": ("time,FCR", ["0,1", "0.01,1", "0.03,1", "0.04,1"], None),
    "at least 3": ("time,FCR", ["0,1", "0.01,1"], None),
    "comment line": ("time,FCR", [*rows_at(100, 4, "1"), "# later"], "# mvc: FCR=1"),
}


@pytest.mark.parametrize("problem", list(BAD_FILES))
def test_read_emg_rejects_bad_files_naming_the_path_and_the_problem(tmp_path, problem):
    spec = BAD_FILES[problem]
    if spec is None:
        path = tmp_path / "missing.csv"
    elif spec == "wrong suffix":
        path = write_csv(tmp_path / "rec.txt", "time,FCR", rows_at(100, 5, "1"))
    else:
        header, rows, mvc = spec
        path = tmp_path / "rec.csv"
        path.write_text("" if not header else "\n".join(
            [header, *([mvc] if mvc else []), *rows]) + "\n")
    with pytest.raises(ValueError) as info:
        emg.read_emg(path)
    message = str(info.value)
    assert message.startswith(str(path)) and problem in message, message


# ----------------------------------------------------------------------- model envelopes


def test_mapping_covers_every_channel_with_groups_of_this_model(model):
    rows = datasets.rows("emg_envelopes_model.csv")
    assert sorted(r["emg_channel"] for r in rows) == sorted(emg.EMG_CHANNELS)
    for r in rows:
        groups = r["model_groups"].split()
        assert groups and all(g in model.muscle_groups for g in groups), r


def test_model_envelopes_take_the_maximum_over_the_mapped_elements(model):
    muscles = model.muscles
    act = np.zeros((3, len(muscles)))

    def put(frame: int, element: str, value: float) -> None:
        act[frame, muscles.index(element)] = value

    put(0, "LU1", 0.4)
    put(0, "DI1_mc2_3", 0.7)  # FDI: max(LU1, DI1 elements)
    put(1, "LU1", 0.9)
    put(2, "DI2_mc3_1", 0.95)  # DI2 is not under the FDI electrode
    put(0, "ED3_terminal", 0.3)
    put(1, "ED5_central", 0.6)
    put(2, "FDS5", 0.8)  # FDS5 is under both the FCU and the FDS electrodes
    put(1, "BIC_long", 1.0)  # no channel
    out = emg.model_envelopes(np.arange(3) / 40, act, muscles, model.muscle_groups)
    assert sorted(out) == sorted(emg.EMG_CHANNELS)
    np.testing.assert_allclose(out["FDI"], [0.7, 0.9, 0.0])
    np.testing.assert_allclose(out["ED"], [0.3, 0.6, 0.0])
    np.testing.assert_allclose(out["FCU"], [0.0, 0.0, 0.8])
    np.testing.assert_allclose(out["FDS"], [0.0, 0.0, 0.8])
    for name in ("FCR", "ECR", "ECU", "APB", "FPB", "ADM"):
        np.testing.assert_allclose(out[name], 0.0)


# --------------------------------------------------------------------------------- compare


def test_compare_measures_shifts_kappa_and_which_channels_count(tmp_path):
    rng = np.random.default_rng(7)
    periods = [(1.0, 2.0), (3.0, 4.0)]
    t, raw_fcr = synthetic_emg(rng, 5.0, periods, level=0.6)
    _, raw_ecu = synthetic_emg(rng, 5.0, periods, level=0.06)  # under 15 % MVC
    emg_env = {"FCR": emg.process_emg(raw_fcr, EMG_RATE, 1.0),
               "ECU": emg.process_emg(raw_ecu, EMG_RATE, 1.0),
               "ADM": emg.process_emg(raw_fcr, EMG_RATE, 1.0)}
    model_time = np.arange(0.0, 5.0, 1 / 40)
    shifted = emg.active_mask([(1.1, 2.1), (3.1, 4.1)], model_time) * 0.5 + 0.01
    zero = np.abs(rng.normal(0.0, 1e-14, len(model_time)))  # a muscle the model leaves off
    result = emg.compare(t, emg_env, model_time, {"FCR": shifted, "ECU": shifted, "ADM": zero})
    fcr, ecu, adm = (result.channels[c] for c in ("FCR", "ECU", "ADM"))
    assert fcr.counts and not ecu.counts and result.counted == ["FCR", "ADM"]
    assert adm.model_periods == [] and adm.unmatched_emg == 2 and adm.kappa == pytest.approx(0)
    assert fcr.onset_mae_s == pytest.approx(0.1, abs=0.03)
    assert fcr.offset_mae_s == pytest.approx(0.1, abs=0.03)
    assert 0.6 < fcr.kappa < 0.95 and fcr.kappa_label in ("substantial", "almost perfect")
    assert result.summary["counted"] == 2 and result.summary["onset_mae_s"] == pytest.approx(
        fcr.onset_mae_s, abs=1e-6)  # ADM has no pairs: no on-set difference
    out = result.plot(tmp_path / "emg.png")
    assert out.stat().st_size > 1000 and sorted(p.name for p in tmp_path.iterdir()) == [
        "emg.png"]


# ------------------------------------------------------------------------------ end to end


def _short_motion(tmp_path):
    """The first 2 s of the bundled task 7 (wrist flexion) as a .mot file."""
    motion = he.Motion.from_file(EXAMPLES / "task7.mot")
    keep = motion.time <= 2.0
    return he.Motion(time=motion.time[keep], q=motion.q[keep], dofs=motion.dofs).save(
        tmp_path / "task7_short.mot")


def test_run_emg_replays_the_motion_and_compares_the_counted_channels(model, tmp_path):
    motion_path = _short_motion(tmp_path)
    rng = np.random.default_rng(8)
    bursts = {"ECU": (0.6, [(0.7, 1.3)]), "ED": (0.4, [(0.6, 1.4)]),
              "FCR": (0.05, [(0.7, 1.3)])}  # FCR stays under 15 % MVC: does not count
    columns = {}
    for name, (level, periods) in bursts.items():
        t, columns[name] = synthetic_emg(rng, 2.0, periods, level=level, rest=0.01)
    lines = ["time," + ",".join(columns), "# mvc: " + ", ".join(f"{c}=1.0" for c in columns)]
    lines += [f"{t[k]:.7f}," + ",".join(f"{columns[c][k]:.6g}" for c in columns)
              for k in range(len(t))]
    emg_path = tmp_path / "emg.csv"
    emg_path.write_text("\n".join(lines) + "\n")

    result = emg.run_emg(model, emg_path, motion_path)
    assert list(result.channels) == ["ECU", "ED", "FCR"]
    assert np.diff(result.model_time) == pytest.approx(1 / 40)
    assert sorted(result.counted) == ["ECU", "ED"]
    for name in result.counted:
        c = result.channels[name]
        assert len(c.emg_periods) == 1
        assert abs(c.emg_periods[0][0] - bursts[name][1][0][0]) < 0.03
        assert math.isfinite(c.kappa) and c.kappa_label != "undefined"
    assert result.summary["counted"] == 2 and result.normalisation == "mvc"


def test_validate_emg_command(tmp_path, capsys):
    from hand_elbow.cli import main

    motion_path = _short_motion(tmp_path)
    rng = np.random.default_rng(2)
    t, ecu = synthetic_emg(rng, 2.0, [(0.7, 1.3)], level=0.6, rest=0.01)
    rows = ["time,ECU", "# mvc: ECU=1.0"]
    rows += [f"{a:.7f},{b:.6g}" for a, b in zip(t, ecu, strict=True)]
    emg_path = tmp_path / "emg.csv"
    emg_path.write_text("\n".join(rows) + "\n")
    out = tmp_path / "emg_out"
    assert main(["validate", "emg", "--emg", str(emg_path), "--motion", str(motion_path),
                 "--out", str(out)]) == 0
    assert (out / "emg.png").stat().st_size > 10_000
    assert "ECU" in (out / "emg_summary.json").read_text()
    assert main(["validate", "emg", "--emg", str(emg_path)]) == 2
    assert "needs --emg" in capsys.readouterr().err


@pytest.mark.slow
def test_the_emg_comparison_can_recruit_the_whole_recording(model, tmp_path):
    # with the trial horizon the model's activations obey first-order activation dynamics
    # (40 frames/s, default time constants), so its on-/off-sets move; the comparison runs.
    # Slow (about 30 s): the power-5 criterion's sequential QPs over the whole recording run
    # to their limit of 50 here (the last change of activation about 6e-6 against 1e-6).
    motion_path = _short_motion(tmp_path)
    rng = np.random.default_rng(3)
    t, ecu = synthetic_emg(rng, 2.0, [(0.7, 1.3)], level=0.6, rest=0.01)
    emg_path = tmp_path / "emg.csv"
    emg_path.write_text("\n".join(["time,ECU", "# mvc: ECU=1.0", *(
        f"{a:.7f},{b:.6g}" for a, b in zip(t, ecu, strict=True))]) + "\n")
    trial = emg.run_emg(model, emg_path, motion_path, horizon="trial")
    frame = emg.run_emg(model, emg_path, motion_path)
    assert trial.counted == frame.counted == ["ECU"]
    assert trial.model["ECU"].shape == frame.model["ECU"].shape
    assert not np.allclose(trial.model["ECU"], frame.model["ECU"])
    from hand_elbow.cli import parser

    assert parser().parse_args(["validate", "emg", "--horizon", "trial"]).horizon == "trial"
