"""The Latin-hypercube sensitivity study (``hand_elbow.studies.sensitivity``), its perturbed
models (``perturbation``) and the r(eps) curves (``reliability``).

Each check compares against an independent computation: the LHS strata recomputed through the
truncated normal's CDF (not the ppf the sampler uses); the parameters' SDs from the CSV read
here with the csv module; the in-place perturbation against a model rebuilt from a perturbed
anatomy spec and from an edited, recompiled MjSpec; the summary's statistics with the
``statistics`` module from the stored per-task results; r(eps) by hand. The study runs use the
quadratic criterion (about 0.4 s a replay instead of about 4 s with the polynomial one); the
criterion does not change what is checked.
"""

from __future__ import annotations

import csv
import math
import statistics

import numpy as np
import pytest
from scipy.stats import truncnorm

import hand_elbow as he
from hand_elbow import datasets
from hand_elbow.cli import main
from hand_elbow.model.spec import WrapRef
from hand_elbow.studies import perturbation, reliability, sensitivity
from hand_elbow.studies.engine import run_study
from hand_elbow.validation.emg import comparison

TRIAL = "thumb_abduction"


@pytest.fixture(scope="module")
def model() -> he.Model:
    return he.build()


@pytest.fixture(scope="module")
def params(model: he.Model) -> list[perturbation.Parameter]:
    return perturbation.parameters(model)


@pytest.fixture(scope="module")
def study_run(tmp_path_factory):
    """A 4-sample study of one trial through the engine (in-process)."""
    study = sensitivity.build_study(samples=4, trials=[TRIAL], seed=7, criterion="quadratic")
    out = tmp_path_factory.mktemp("sens") / "a"
    run = run_study(study, out, workers=1, progress=False)
    return study, run


# -- sampling -----------------------------------------------------------------------------------

def test_same_seed_same_matrix_bit_for_bit_other_seed_differs(params):
    a = sensitivity.sample_matrix(params, 25, 11)
    b = sensitivity.sample_matrix(params, 25, 11)
    c = sensitivity.sample_matrix(params, 25, 12)
    assert a.shape == (25, len(params))
    assert a.tobytes() == b.tobytes()
    assert not np.allclose(a, c)


def test_matrix_is_a_latin_hypercube_and_truncated(params):
    n = 40
    x = sensitivity.sample_matrix(params, n, 3)
    mean = np.array([p.mean for p in params])
    sd = np.array([p.sd for p in params])
    lo = np.array([p.lower for p in params])
    hi = np.array([p.upper for p in params])
    z = (x - mean) / sd
    assert np.all(z >= lo - 1e-9) and np.all(z <= hi + 1e-9)
    assert np.all(np.abs(z) <= 3.0 + 1e-9)
    # each of the n equal-probability strata of every parameter holds exactly one sample
    u = truncnorm.cdf(z, lo, hi)
    strata = np.floor(u * n).astype(int)
    for j in range(len(params)):
        assert sorted(strata[:, j]) == list(range(n)), params[j].name
    pcsa = [j for j, p in enumerate(params) if p.kind == "pcsa"]
    assert np.all(x[:, pcsa] >= 0.1 * mean[pcsa] - 1e-9)


def test_bad_sampling_input():
    with pytest.raises(ValueError, match="samples"):
        sensitivity.sample_matrix([], 0, 1)
    with pytest.raises(ValueError, match="seed"):
        sensitivity.sample_matrix([], 3, -1)
    with pytest.raises(ValueError, match="allowed: finger_abduction"):
        sensitivity.build_study(samples=2, trials=["thumb_wiggle"])
    with pytest.raises(ValueError, match="criterion"):
        sensitivity.build_study(samples=2, criterion="cubic")


# -- parameters ---------------------------------------------------------------------------------

def _table() -> dict[str, dict[str, str]]:
    with open(datasets.DATA_DIR / "muscles_havelkova2020.csv", newline="") as f:
        return {r["muscle"]: r for r in csv.DictReader(f)}


def test_parameter_sds_from_the_table(params):
    rows = _table()
    by_name = {p.name: p for p in params}
    fcu = rows["flexor carpi ulnaris"]
    h, w = float(fcu["pcsa_height_mm"]), float(fcu["pcsa_width_mm"])
    sh, sw = float(fcu["pcsa_height_sd_mm"]), float(fcu["pcsa_width_sd_mm"])
    p = by_name["pcsa:FCU"]
    assert p.mean == pytest.approx(float(fcu["pcsa_mm2"]))
    assert p.sd == pytest.approx(math.pi / 4 * math.sqrt((w * sh) ** 2 + (h * sw) ** 2))
    assert p.elements == ("FCU",)
    # the FDS origin area is split among the four slips: each has half the area's SDs
    fds = next(r for n, r in rows.items() if n.startswith("flexor digitorum superficialis, h"))
    site = by_name["site:FDS2-P1_r:height"]
    assert site.sd == pytest.approx(float(fds["origin_height_sd_mm"]) / 2)
    assert by_name["site:FDS2-P1_r:width"].sd == pytest.approx(
        float(fds["origin_width_sd_mm"]) / 2)
    assert by_name["site:FDS2-P1_r:third"].sd == 1.0
    # an intrinsic muscle alone in its area keeps the full SDs
    fdmb = rows["flexor digiti minimi brevis"]
    assert by_name["site:FDMB_origin:height"].sd == pytest.approx(
        float(fdmb["origin_height_sd_mm"]))
    # an extensor's two slips share their origin site: one parameter triple for both
    shared = by_name["site:EDC2-P1_r:height"]
    assert set(shared.elements) == {"ED2_central", "ED2_terminal"}
    frame = np.array([by_name[f"site:FDS2-P1_r:{k}"].direction
                      for k in ("height", "width", "third")])
    assert np.allclose(frame @ frame.T, np.eye(3), atol=1e-12)


def test_only_plain_origins_and_insertions_are_perturbed(model, params):
    sites = {p.target for p in params if p.kind == "site"}
    assert sites
    for m in model.spec.muscles:
        path = m.path
        for k, el in enumerate(path):
            if el not in sites:
                continue
            assert k in (0, len(path) - 1), f"{el} is a via point of {m.name}"
            neighbour = path[1] if k == 0 else path[-2]
            assert not isinstance(neighbour, WrapRef), f"{el} is a wrap end of {m.name}"
    excluded = perturbation.excluded_sites(model)
    for d in range(2, 6):
        assert f"FDP{d}_lumbrical_origin" in excluded
        assert f"FDP{d}_lumbrical_origin" not in sites
    elbow = {"BIC_long", "BRA", "TRI_lat", "PT", "SUP"}
    assert not any(set(p.elements) & elbow for p in params)


# -- perturbing a model -------------------------------------------------------------------------

def _values(params, seed=5):
    return sensitivity.sample_matrix(params, 3, seed)[1]


def test_in_place_perturbation_equals_recompiled_models(model, params):
    values = _values(params)
    cheap = perturbation.Perturbation(he.build(), params)
    standard_sites = cheap.model.mj_model.site_pos.copy()
    edited = cheap.apply(values)
    from_spec = perturbation.rebuild(model, params, values, "spec")
    from_mjspec = perturbation.rebuild(model, params, values, "mjspec")
    rng = np.random.default_rng(0)
    lo, hi = model.mj_model.jnt_range.T
    for q in [np.zeros(len(model.dofs)), *(lo + (hi - lo) * rng.random((3, len(lo))))]:
        arms = edited.moment_arms(q)
        assert np.max(np.abs(arms - from_spec.moment_arms(q))) < 1e-12
        # the MJCF text holds positions to about 1e-7 m
        assert np.max(np.abs(arms - from_mjspec.moment_arms(q))) < 1e-5
        assert np.max(np.abs(arms - model.moment_arms(q))) > 1e-4  # the sample moved sites
    assert np.array_equal(edited.strength, from_spec.strength)
    assert np.allclose(edited.strength, from_mjspec.strength, rtol=1e-12)
    assert np.allclose(edited.mj_model.actuator_gainprm[:len(model.muscles), 2],
                       from_spec.mj_model.actuator_gainprm[:len(model.muscles), 2], rtol=1e-12)
    # and the replay: 20 frames of a trial at the EMG validation's rate
    path = datasets.DATA_DIR / "examples" / "task4.mot"
    motion = comparison._motion_at_rate(he.Motion.from_file(path, model=model), 40.0, path)
    short = he.Motion(time=motion.time[:20], q=motion.q[:20], dofs=motion.dofs)
    a, b = he.replay(edited, short), he.replay(from_spec, short)
    assert np.max(np.abs(a.muscle_force - b.muscle_force)) < 1e-6
    assert np.max(np.abs(a.joint_reaction["wrist"] - b.joint_reaction["wrist"])) < 1e-6
    cheap.reset()
    assert np.array_equal(cheap.model.mj_model.site_pos, standard_sites)
    assert np.array_equal(cheap.model.strength, model.strength)


def test_bad_sample_length(model, params):
    with pytest.raises(ValueError, match="parameters"):
        perturbation.Perturbation(he.build(), params).apply(np.zeros(3))
    with pytest.raises(ValueError, match="method"):
        perturbation.rebuild(model, params, _values(params), "xml")


# -- r(eps) -------------------------------------------------------------------------------------

def test_r_curve_by_hand():
    d = np.array([-0.05, 0.02, 0.1, np.nan])
    r = reliability.r_curve(d, np.array([0.0, 0.02, 0.03, 0.1, 0.2]))
    assert r.tolist() == [0.0, 0.0, 0.25, 0.5, 0.75]
    assert np.isnan(reliability.r_curve(np.array([]), np.array([0.1]))).all()
    assert reliability.relative_differences(np.array([1.1, 0.8]), 1.0) == pytest.approx(
        [0.1, -0.2])
    with pytest.raises(ValueError, match="eps"):
        reliability.r_curve(d, np.array([-1.0]))


# -- a small study through the engine -----------------------------------------------------------

def test_summary_recomputed_from_the_stored_results(study_run):
    study, run = study_run
    assert run.counts["failed"] == 0 and not run.failed
    results = run.results()
    assert sorted(results) == sorted(t.key for t in study.tasks)
    summary = sensitivity.summarize(study.spec, results, run.failed)
    s = summary["trials"][TRIAL]
    assert s["samples_done"] == 4 and s["samples_failed"] == 0
    samples = [results[f"s{i:04d}/{TRIAL}"] for i in range(4)]
    standard = results[f"standard/{TRIAL}"]
    for name in ("reaction_wrist", "reaction_cmc1", "reaction_mcp1", "activation_mean_APB"):
        values = [r[name] for r in samples]
        o = s["outputs"][name]
        assert o["mean"] == pytest.approx(statistics.mean(values), rel=1e-12)
        assert o["sd"] == pytest.approx(statistics.stdev(values), rel=1e-12)
        assert o["cv"] == pytest.approx(statistics.stdev(values) / abs(statistics.mean(values)),
                                        rel=1e-12)
        assert o["standard"] == standard[name]
    # r(eps) of the wrist reaction at eps = 0.02 (index 2), by hand from the stored values
    ref = standard["reaction_wrist"]
    inside = sum(abs(r["reaction_wrist"] - ref) / abs(ref) < 0.02 for r in samples)
    assert s["r_reaction"]["wrist"][2] == pytest.approx(inside / 4)
    # on-set r(eps) at 0.1 s: pooled over the standard's periods, unmatched periods outside
    d = np.concatenate([r["onset_diff_FPB"] for r in samples])
    n_in = sum(1 for x in d if math.isfinite(x) and abs(x) < 0.1)
    assert s["r_onset"]["FPB"][10] == pytest.approx(n_in / len(d))
    # the standard model against itself: no difference at all
    assert np.all(np.nan_to_num(standard["onset_diff_FPB"], nan=0.0) == 0.0)
    # the samples change the reactions, but not beyond reason
    assert statistics.stdev(r["reaction_wrist"] for r in samples) > 0
    assert all(abs(r["reaction_wrist"] - ref) / ref < 0.5 for r in samples)


def test_same_seed_same_results_other_seed_differs(study_run, tmp_path):
    study, run = study_run
    again = run_study(sensitivity.build_study(samples=4, trials=[TRIAL], seed=7,
                                              criterion="quadratic"),
                      tmp_path / "b", workers=1, progress=False)
    first, second = run.results(), again.results()
    assert sorted(first) == sorted(second)
    for key in first:
        assert sorted(first[key]) == sorted(second[key])
        for name, value in first[key].items():
            np.testing.assert_array_equal(value, second[key][name], err_msg=f"{key} {name}")
    other = run_study(sensitivity.build_study(samples=1, trials=[TRIAL], seed=8,
                                              criterion="quadratic"),
                      tmp_path / "c", workers=1, progress=False).results()
    assert other[f"s0000/{TRIAL}"]["reaction_wrist"] != first[f"s0000/{TRIAL}"]["reaction_wrist"]
    assert other[f"standard/{TRIAL}"]["reaction_wrist"] == \
        first[f"standard/{TRIAL}"]["reaction_wrist"]


def test_outputs_written_and_summary_pure(study_run):
    study, run = study_run
    summary = sensitivity.write_outputs(run, study.spec)
    out = run.out_dir
    for name in ("summary.json", "report.md", "report.html", f"reactions_{TRIAL}.png",
                 f"r_eps_{TRIAL}.png"):
        assert (out / name).exists(), name
    assert summary == sensitivity.summarize(study.spec, run.results(), run.failed)
    text = (out / "report.md").read_text()
    assert "| wrist |" in text and "Failed tasks" in text


def test_the_study_can_recruit_each_trial_as_a_whole(study_run, tmp_path):
    study, run = study_run
    trial = sensitivity.build_study(samples=1, trials=[TRIAL], seed=7, horizon="trial")
    assert trial.spec["horizon"] == "trial" and study.spec["horizon"] == "frame"
    done = run_study(trial, tmp_path / "t", workers=1, progress=False)
    assert not done.failed
    summary = sensitivity.summarize(trial.spec, done.results(), done.failed)
    assert summary["horizon"] == "trial"
    # the same standard model and trial, recruited over the whole trial: other loads
    key = f"standard/{TRIAL}"
    assert done.results()[key]["reaction_wrist"] != run.results()[key]["reaction_wrist"]
    with pytest.raises(ValueError, match="horizon"):
        sensitivity.build_study(samples=1, trials=[TRIAL], horizon="week")


def test_cli_bad_trial_exits_2(tmp_path, capsys):
    status = main(["study", "sensitivity", "--samples", "2", "--trials", "nope",
                   "--out", str(tmp_path / "x")])
    assert status == 2
    assert "allowed: finger_abduction" in capsys.readouterr().err


def _stored_keys(folder) -> list[str]:
    import glob

    import pyarrow.parquet as pq

    return [k for f in sorted(glob.glob(str(folder / "parts" / "*.parquet")))
            for k in pq.read_table(f).column("key").to_pylist()]


@pytest.mark.slow
def test_a_study_killed_half_way_resumes_to_the_uninterrupted_summary(tmp_path):
    """The command, killed with SIGKILL (its whole process group, workers included) once the
    store holds about half the tasks, then rerun on the same folder, ends with the summary of a
    run that was never interrupted; every task stored once."""
    import json
    import os
    import signal
    import subprocess
    import sys
    import time

    command = [sys.executable, "-m", "hand_elbow.cli", "study", "sensitivity", "--samples",
               "20", "--workers", "2", "--no-progress", "--out"]
    cut, whole = tmp_path / "cut", tmp_path / "whole"
    n_tasks = 21 * len(sensitivity.TRIALS)
    proc = subprocess.Popen([*command, str(cut)], start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None:
        if (cut / "parts").is_dir() and len(_stored_keys(cut)) >= n_tasks // 2:
            break
        time.sleep(0.1)
    assert proc.poll() is None, "the study ended before it could be killed half way"
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    assert 0 < len(_stored_keys(cut)) < n_tasks
    for folder in (cut, whole):
        subprocess.run([*command, str(folder)], check=True, capture_output=True)
    keys = _stored_keys(cut)
    assert len(keys) == len(set(keys)) == n_tasks

    def summary(folder):
        s = json.loads((folder / "summary.json").read_text())
        s.pop("elapsed_s")
        return s

    assert summary(cut) == summary(whole)
