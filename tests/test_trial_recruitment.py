"""Whole-trial recruitment with activation dynamics (``Recruitment(horizon="trial")``)."""

from __future__ import annotations

import numpy as np
import pytest
import qpsolvers

import hand_elbow as he
from hand_elbow.cli import main, parser
from hand_elbow.datasets import DATA_DIR
from hand_elbow.formats.angles import write_angles
from hand_elbow.recruitment import Recruitment, trial_problem

pytestmark = pytest.mark.filterwarnings("ignore::hand_elbow.ReservesWarning")
TAUS = (0.015, 0.050)  # activation, deactivation (s)


def _task(n_frames: int, task: int = 7, start: int = 0) -> he.Motion:
    """``n_frames`` of a bundled task (100 Hz joint angles)."""
    motion = he.Motion.from_file(DATA_DIR / "examples" / f"task{task}.mot")
    cut = slice(start, start + n_frames)
    return he.Motion(time=motion.time[cut], q=motion.q[cut], dofs=motion.dofs)


def _qp_vector(model: he.Model, results: he.Results, rec: Recruitment) -> np.ndarray:
    """The trial problem's variables (forces N, reserves N m of the balanced DOFs, frame
    after frame) read from ``Results`` through ``problem.names``."""
    free = {model.dofs.index(d) for d in rec.free_dofs if d in model.dofs}
    out = []
    for k in range(len(results.time)):
        out.extend(results.muscle_force[k])
        out.extend(results.reserve[k, j] for j in range(len(model.dofs)) if j not in free)
    return np.array(out)


def _qp_objective(problem: qpsolvers.Problem, x: np.ndarray) -> float:
    return float(0.5 * x @ (problem.P @ x) + problem.q @ x)


def _frame_objective(model: he.Model, results: he.Results, rec: Recruitment) -> float:
    """The criterion summed over frames, by hand: sum a^2 + w r^2 over the balanced DOFs."""
    free = [model.dofs.index(d) for d in rec.free_dofs if d in model.dofs]
    reserve = np.delete(results.reserve, free, axis=1)
    return float(np.sum(results.activation ** 2) + rec.reserve_weight * np.sum(reserve ** 2))


@pytest.mark.parametrize("taus", [(0.0, 0.0), (1e-3, 1e-3)])
def test_open_time_constants_give_the_framewise_optimum(reference_model, taus):
    # tau = 1e-3 s at 100 Hz: exp(-10) = 4.5e-5, the rows are there but barely bind
    motion = _task(30)
    framewise = he.replay(reference_model, motion)
    rec = Recruitment(horizon="trial", activation_time_constants_s=taus)
    trial = he.replay(reference_model, motion, recruitment=rec)
    assert trial.activation.shape == framewise.activation.shape
    assert trial.status == framewise.status
    f, t = (_frame_objective(reference_model, r, rec) for r in (framewise, trial))
    assert abs(t - f) <= 1e-6 * f


def test_physiological_time_constants_bind_and_hold(reference_model):
    motion = _task(40)
    rec = Recruitment(horizon="trial", activation_time_constants_s=TAUS)
    trial = he.replay(reference_model, motion, recruitment=rec)
    framewise = he.replay(reference_model, motion)
    a = trial.activation
    # the exact reachable set of first-order dynamics, written out independently
    dt = np.diff(motion.time)[:, None]
    rise = 1.0 - (1.0 - a[:-1]) * np.exp(-dt / TAUS[0])
    decay = a[:-1] * np.exp(-dt / TAUS[1])
    assert np.all(a[1:] <= rise + 1e-6)
    assert np.all(a[1:] >= decay - 1e-6)
    # frame-wise static optimization breaks them: the coupling is not idle here
    af = framewise.activation
    assert np.any(af[1:] < af[:-1] * np.exp(-dt / TAUS[1]) - 1e-4)
    f, t = (_frame_objective(reference_model, r, rec) for r in (framewise, trial))
    assert t > f * (1 + 1e-6)

    # equilibrium of every frame in the independently stated trial problem, through its names
    problem = trial_problem(reference_model, motion, rec)
    x = _qp_vector(reference_model, trial, rec)
    residual = problem.A @ x - problem.b
    assert np.all(np.abs(residual) <= 1e-6 * (1.0 + np.abs(problem.b)))
    assert np.all(problem.G @ x <= problem.h + 1e-6)
    assert np.all(x >= problem.lb - 1e-9) and np.all(x <= problem.ub + 1e-9)
    # and the optimum: Clarabel on the problem in forces
    reference = qpsolvers.solve_problem(problem, solver="clarabel", tol_gap_abs=1e-9,
                                        tol_gap_rel=1e-9, tol_feas=1e-9)
    assert reference.found
    best = _qp_objective(problem, reference.x)
    assert abs(_qp_objective(problem, x) - best) <= 1e-5 * abs(best)


@pytest.mark.slow
def test_a_200_frame_trial_matches_clarabel(reference_model):
    motion = _task(200)
    rec = Recruitment(horizon="trial")
    trial = he.replay(reference_model, motion, recruitment=rec)
    problem = trial_problem(reference_model, motion, rec)
    x = _qp_vector(reference_model, trial, rec)
    assert np.all(np.abs(problem.A @ x - problem.b) <= 1e-6 * (1.0 + np.abs(problem.b)))
    reference = qpsolvers.solve_problem(problem, solver="clarabel", tol_gap_abs=1e-9,
                                        tol_gap_rel=1e-9, tol_feas=1e-9,
                                        direct_solve_method="qdldl")
    assert reference.found
    best = _qp_objective(problem, reference.x)
    assert abs(_qp_objective(problem, x) - best) <= 1e-5 * abs(best)


def _trial_solution(model: he.Model, motion: he.Motion, rec: Recruitment):
    from hand_elbow.recruitment import TrialSolver
    from hand_elbow.recruitment.trial import motion_problems

    return TrialSolver(model, rec).solve(motion_problems(model, motion, rec), motion.time)


def test_the_trial_solvers_agree_and_the_banded_answer_is_certified(reference_model):
    motion = _task(30, start=40)
    answers = {}
    for name in ("banded", "clarabel", "osqp"):
        answers[name] = _trial_solution(reference_model, motion,
                                        Recruitment(horizon="trial", trial_solver=name))
    banded = answers["banded"]
    assert banded.solver == "banded" and 0 < banded.kkt <= 1e-7
    assert answers["clarabel"].solver == "clarabel"
    assert answers["osqp"].solver in ("osqp", "clarabel")  # OSQP's own answer if certified
    for other in ("clarabel", "osqp"):
        assert abs(answers[other].qp_objective - banded.qp_objective) <= (
            1e-6 * abs(banded.qp_objective))


def test_a_binding_rise_limit_is_put_back_and_held(reference_model):
    # tau_act = 0.5 s: an activation rises at most about 2 % of its headroom per 10 ms frame,
    # so the rise rows, left out of the banded solver's first solve, bind and must come back
    motion = _task(40, start=30)
    slow_rise = (0.5, 0.05)
    rec = Recruitment(horizon="trial", activation_time_constants_s=slow_rise)
    banded = _trial_solution(reference_model, motion, rec)
    a = banded.activation
    rise = 1.0 - (1.0 - a[:-1]) * np.exp(-np.diff(motion.time)[:, None] / slow_rise[0])
    assert np.all(a[1:] <= rise + 1e-6)
    assert np.any(a[1:] >= rise - 1e-7)  # binding somewhere
    assert banded.solver == "banded"
    reference = _trial_solution(reference_model, motion, Recruitment(
        horizon="trial", activation_time_constants_s=slow_rise, trial_solver="clarabel"))
    assert abs(reference.qp_objective - banded.qp_objective) <= (
        1e-6 * abs(reference.qp_objective))


def test_an_uncertified_banded_answer_goes_to_clarabel(reference_model, monkeypatch):
    from hand_elbow.recruitment import trial

    motion = _task(12)
    rec = Recruitment(horizon="trial")
    good = _trial_solution(reference_model, motion, rec)
    # a banded answer that fails its certificate (every multiplier doubled) is not kept
    original = trial.BandedQP.solve

    def wrong_multipliers(self, *args, **kwargs):
        result = original(self, *args, **kwargs)
        result.z = 2.0 * result.z + 1.0
        return result

    monkeypatch.setattr(trial.BandedQP, "solve", wrong_multipliers)
    fallback = _trial_solution(reference_model, motion, rec)
    assert fallback.solver == "clarabel"
    assert abs(fallback.qp_objective - good.qp_objective) <= 1e-6 * abs(good.qp_objective)


def test_the_trial_problem_stacks_the_frame_wise_problems(reference_model):
    # the trial QP is assembled for all frames at once; each frame's block must be the QP the
    # frame-wise solver states for that frame (RecruitmentSolver.qpsolvers_problem)
    import scipy.sparse as sp

    from hand_elbow.recruitment import TrialSolver
    from hand_elbow.recruitment.trial import motion_problems

    motion = _task(6, start=20)
    rec = Recruitment(horizon="trial", min_activation={reference_model.muscles[5]: 0.02})
    solver = TrialSolver(reference_model, rec)
    problems = motion_problems(reference_model, motion, rec)
    activation = np.random.default_rng(0).uniform(0.0, 0.3, (6, solver.n_m))
    for kwargs in ({}, {"in_forces": True}, {"activation": activation, "in_forces": True}):
        whole = solver.problem(problems, motion.time, **kwargs)
        weights = (solver.frame.polynomial_weights(activation) if "activation" in kwargs
                   else (np.full((6, solver.n_m), 2.0), np.zeros((6, solver.n_m))))
        parts = [solver.frame.qpsolvers_problem(fp, (weights[0][k], weights[1][k]),
                                                in_forces=kwargs.get("in_forces", False))
                 for k, fp in enumerate(problems)]
        for name in ("P", "A"):
            stacked = sp.block_diag([getattr(p, name) for p in parts])
            assert abs(getattr(whole, name) - stacked).max() == 0.0
        lumbricals = sp.block_diag([p.G for p in parts])
        assert abs(whole.G[:lumbricals.shape[0]] - lumbricals).max() == 0.0
        for name in ("q", "b", "lb", "ub"):
            assert np.array_equal(getattr(whole, name),
                                  np.concatenate([getattr(p, name) for p in parts]))


def test_trial_problem_names_map_onto_the_results(reference_model):
    motion = _task(5)
    rec = Recruitment(horizon="trial")
    problem = trial_problem(reference_model, motion, rec)
    free = {d for d in rec.free_dofs if d in reference_model.dofs}
    per_frame = len(reference_model.muscles) + len(reference_model.dofs) - len(free)
    assert len(problem.names) == 5 * per_frame == len(problem.q)
    assert len(set(problem.names)) == len(problem.names)
    assert problem.names[per_frame] == f"{reference_model.muscles[0]}@1"
    fds2 = problem.names.index("FDS2@3")
    # a force variable: bounded by that muscle's strength in N (simple strength model)
    assert problem.ub[fds2] == pytest.approx(
        reference_model.strength[reference_model.muscles.index("FDS2")])
    assert "reserve_wrist_flexion@3" in problem.names
    assert not any(n.startswith("reserve_shoulder_elevation@") for n in problem.names)


def test_polynomial_trial_with_open_limits_is_the_framewise_polynomial(reference_model):
    motion = _task(8)
    poly = dict(criterion="polynomial", power=3.0)
    framewise = he.replay(reference_model, motion, recruitment=Recruitment(**poly))
    trial = he.replay(reference_model, motion, recruitment=Recruitment(
        **poly, horizon="trial", activation_time_constants_s=(0.0, 0.0)))
    f, t = (float(np.sum(r.activation ** 3)) for r in (framewise, trial))
    assert abs(t - f) <= 1e-6 * f


def test_bad_settings_raise_clear_errors(reference_model):
    with pytest.raises(ValueError, match="horizon"):
        Recruitment(horizon="week")
    with pytest.raises(ValueError, match="activation_time_constants_s"):
        Recruitment(activation_time_constants_s=(-0.01, 0.05))
    with pytest.raises(ValueError, match="activation_time_constants_s"):
        Recruitment(activation_time_constants_s=(0.01,))
    with pytest.raises(ValueError, match="minmax"):
        Recruitment(horizon="trial", criterion="minmax")
    with pytest.raises(ValueError, match="trial_solver"):
        Recruitment(horizon="trial", trial_solver="cvxpy")
    motion = _task(5)
    with pytest.raises(ValueError, match="free_valgus"):
        he.replay(reference_model, motion, recruitment=Recruitment(horizon="trial"),
                  free_valgus=True)


def test_cli_replay_takes_the_horizon(tmp_path):
    args = parser().parse_args(["replay", "x.mot", "--horizon", "trial", "--out", "o"])
    assert args.horizon == "trial" and args.trial_solver == "banded"
    args = parser().parse_args(["replay", "x.mot", "--horizon", "trial", "--trial-solver",
                                "osqp", "--out", "o"])
    assert args.trial_solver == "osqp"
    motion = _task(20)
    trial = write_angles(tmp_path / "short.mot", motion.time, motion.dofs, motion.q)
    out = tmp_path / "out"
    assert main(["replay", str(trial), "--horizon", "trial", "--out", str(out)]) in (0, 1)
    assert any(out.iterdir())


def test_windows_cover_every_frame_once_and_overlap():
    from hand_elbow.recruitment.trial import windows

    assert windows(10, 16) == [(0, 10, 10)] == windows(10, 0)
    parts = windows(103, 16)
    kept = [k for first, _, keep in parts for k in range(first, keep)]
    assert kept == list(range(103))
    for (first, stop, keep), (nxt, _, _) in zip(parts, parts[1:], strict=False):
        assert stop - first == 16 and keep == nxt and stop - keep == 4


def test_windowed_trial_keeps_the_dynamics_across_seams(reference_model):
    motion = _task(40)
    whole = he.replay(reference_model, motion, recruitment=Recruitment(horizon="trial"))
    rec = Recruitment(horizon="trial", window_frames=16)
    windowed = he.replay(reference_model, motion, recruitment=rec)
    a = windowed.activation
    dt = np.diff(motion.time)[:, None]
    assert np.all(a[1:] <= 1.0 - (1.0 - a[:-1]) * np.exp(-dt / TAUS[0]) + 1e-6)
    assert np.all(a[1:] >= a[:-1] * np.exp(-dt / TAUS[1]) - 1e-6)
    # feasible for the whole trial's problem, so no better than its optimum, and close to it
    best, got = (_frame_objective(reference_model, r, rec) for r in (whole, windowed))
    assert best * (1 - 1e-6) <= got <= best * (1 + 1e-3)
    with pytest.raises(ValueError, match="window_frames"):
        Recruitment(horizon="trial", window_frames=3)
