"""Whole-trial recruitment: one QP over all frames of a trial, coupled by activation dynamics
(``Recruitment(horizon="trial")``), solved by a banded interior point (or OSQP, or Clarabel).

Static optimization shares each frame's load on its own, so an activation can jump from 0 to 1
between two frames 10 ms apart. Here the frames' problems (``build_frame``, each stated by
``RecruitmentSolver.qpsolvers_problem`` exactly as the frame-wise solver states it: the
equilibrium of the balanced DOFs, 0 <= a <= 1, the lumbrical constraints, the reserves) are
stacked block-diagonally and coupled by first-order activation dynamics between consecutive
frames. The criterion is the sum over the frames of the frame criterion (quadratic, or the
polynomial sum a^p by sequential QPs as frame-wise).

Activation dynamics. With excitation u in [0, 1] held over a frame (zero-order hold) and
da/dt = (u - a) / tau, tau = tau_act while the activation rises (u > a) and tau_deact while it
decays (u < a) (the usual first-order model, e.g. Thelen 2003 with a constant time constant per
direction), the activation reached after dt from a_t is a_{t+1} = u + (a_t - u) exp(-dt/tau),
increasing in u; over u in [0, 1] the reachable set is exactly

    a_t exp(-dt/tau_deact)  <=  a_{t+1}  <=  1 - (1 - a_t) exp(-dt/tau_act)

(u = 0 and u = 1). Both bounds are linear in (a_t, a_{t+1}): two rows per muscle and frame
pair, ``a_{t+1} - e_d a_t >= 0`` and ``a_{t+1} - e_a a_t <= 1 - e_a`` with
e = exp(-dt/tau) (``activation_rate_factors``); dt is each pair's own time step. For small
dt/tau they are the linear rate limits -a_t dt/tau_deact <= a_{t+1} - a_t <= (1 - a_t)
dt/tau_act; a time constant of 0 lifts its limit (e = 0: the rows are the bounds 0 <= a <= 1
already there, and are left out). The first frame's activation is free (no initial state).

Solving (``Recruitment.trial_solver``). Every frame's QP is strictly convex in its muscles'
activations and reserves, and the reserves enter only their own frame's equilibrium rows, so
they can be eliminated exactly (r = tau - M a): what is left is a QP in the activations with a
dense Hessian block per frame and rows that couple a frame only to the next. Its Newton
systems are banded (half-bandwidth: the number of muscles), which the default ``"banded"``
solver (``hand_elbow.recruitment.banded_qp``: Mehrotra's interior point, one LAPACK banded
Cholesky factorisation per Newton step) exploits: its cost grows linearly with the trial's
length. It starts from the frame-wise quadratic optimum (DAQP, one pass over the frames) and
first leaves out the rows that seldom bind (the upper bounds and the rise limits), putting all
rows back and solving again only if its answer breaks one of them. The answer, with the
reserves and equilibrium multipliers recovered, is kept only if the KKT certificate of the
full problem (``kkt_violation``) holds to ``Recruitment.tolerance``; else
Clarabel solves the full sparse problem (``TrialSolution.solver`` says which answered).
``"osqp"`` is OSQP set up once per trial in activations, run to ``OSQP_ACCURACY``, polished and
certified the same way (Clarabel where not); ``"clarabel"`` is Clarabel alone. The polynomial
criterion's sequential QPs change only the objective (a diagonal curvature and a linear term)
and start from the previous QP's answer. As frame-wise, the reserves (and the free DOFs'
torques) are then recomputed from the clipped activations so that every frame's equilibrium
holds exactly.

Cost (the README's trial-recruitment block, from ``benchmarks/trial_recruitment.py``). The trial
problem has about 120 variables and 400 rows per frame on WRAP-SINGLE. The banded solver takes
about 20 Newton steps whatever the trial's length, each dominated by the factorisation (about
0.1 s per 1,000 frames on one core), so it stays several times slower than frame-wise DAQP.
OSQP's ADMM seldom certifies trials of 50 frames or more, and the general sparse
factorisations (OSQP's and Clarabel's QDLDL) fill in: Clarabel takes about 7 s for 200 frames.
"""

from __future__ import annotations

import dataclasses
import math
import time as _time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import osqp
import qpsolvers
import scipy.sparse as sp

from hand_elbow.dynamics.external import ExternalForce, checked_loads
from hand_elbow.model.compiled import Model
from hand_elbow.motion import Motion
from hand_elbow.recruitment.banded_qp import BandedQP
from hand_elbow.recruitment.problem import FrameProblem, build_frame
from hand_elbow.recruitment.qp import variable_names
from hand_elbow.recruitment.settings import Recruitment
from hand_elbow.recruitment.solver import (
    FrameSolution,
    RecruitmentSolver,
    kkt_violation,
    solver_accuracy,
)
from hand_elbow.results import ReservesWarning

# OSQP runs to OSQP_ACCURACY (at most OSQP_MAX_ITER iterations), polishes (solves the KKT system
# of the active set it found: exact when that set is right) and is checked by the KKT
# certificate; Clarabel answers where it is not certified. On this problem ADMM converges
# slowly: 700-1,000 iterations for 20-50 frames of the bundled tasks, and polishing often
# fails from 50 frames on (measured; tighter accuracies did not help), so Clarabel answers most
# trials of that length.
OSQP_ACCURACY = 1e-4
OSQP_MAX_ITER = 2000
FALLBACK = "clarabel"
# The banded interior point starts from the frame-wise optimum with slacks and multipliers of
# at least BANDED_INTERIOR (activation units; 3e-3 to 1e-1 all took 17-23 Newton steps on the
# benchmark's 1,000 frames) and stops at Recruitment.tolerance.
BANDED_INTERIOR = 1e-2
BAND_CHUNK_FRAMES = 64
# Clarabel's QDLDL factorisation is several times faster than its default (faer) here (0.56 s
# against 3.6 s for a 50-frame trial).
FALLBACK_OPTIONS = {"direct_solve_method": "qdldl"}


def activation_rate_factors(dt: np.ndarray, time_constants_s: tuple[float, float]
                            ) -> tuple[np.ndarray, np.ndarray]:
    """(e_a, e_d) = (exp(-dt/tau_act), exp(-dt/tau_deact)) per time step ``dt`` (s) of the
    activation dynamics (module docstring): a_{t+1} <= 1 - (1 - a_t) e_a and
    a_{t+1} >= a_t e_d. A time constant of 0 gives 0 (no limit)."""
    dt = np.asarray(dt, dtype=float)
    if np.any(dt <= 0) or not np.all(np.isfinite(dt)):
        raise ValueError("activation dynamics: the frames' times must increase strictly")
    out = []
    for tau in time_constants_s:
        out.append(np.exp(-dt / tau) if tau > 0 else np.zeros_like(dt))
    return out[0], out[1]


@dataclass
class TrialSolution:
    """A trial's answer: ``frames`` (one ``FrameSolution`` per frame, as the frame-wise solver
    gives them), ``objective`` (the criterion over the trial: sum over frames and muscles of
    a^p, reserves not counted), ``qp_objective`` (the last QP's 1/2 x'Px + q'x at the
    accepted answer, in activations, reserves included; NaN when solved in windows),
    ``solver`` (``"banded"``, ``"osqp"``, ``"clarabel"``, or with windows those used joined by
    ``+``), ``iterations`` (QPs solved), ``solver_iterations`` (the trial solver's own
    iterations over all QPs: Newton steps of the banded interior point, or OSQP's ADMM
    iterations), ``kkt`` (the largest KKT violation of the accepted banded or OSQP answers;
    NaN where Clarabel answered, which is trusted), ``converged`` (the polynomial
    iteration's last largest change of activation was below 10 x ``tolerance`` in every
    window), ``seconds`` (set-up and solve, s),
    ``message`` (why not solved), ``names`` (the trial problem's variable names)."""

    frames: list[FrameSolution]
    objective: float
    qp_objective: float
    solver: str
    iterations: int
    solver_iterations: int
    kkt: float
    converged: bool
    seconds: float
    message: str = ""
    names: list[str] = field(default_factory=list, repr=False)

    @property
    def activation(self) -> np.ndarray:
        """(T, n_muscles) activations."""
        return np.array([f.activation for f in self.frames])

    @property
    def force(self) -> np.ndarray:
        """(T, n_muscles) N."""
        return np.array([f.force for f in self.frames])


class TrialSolver:
    """Whole-trial recruitment of one model with one ``Recruitment`` (module docstring): the
    frames' problems come from ``build_frame``, their QPs from
    ``RecruitmentSolver.qpsolvers_problem``."""

    def __init__(self, model: Model, recruitment: Recruitment) -> None:
        if recruitment.criterion not in ("quadratic", "polynomial"):
            raise ValueError(f"whole-trial recruitment takes criterion 'quadratic' or "
                             f"'polynomial', not {recruitment.criterion!r}")
        self.model = model
        self.recruitment = recruitment
        self.frame = RecruitmentSolver(model, recruitment)
        self.n_m = self.frame.n_m
        self.n = self.frame.n  # variables per frame: activations (or forces), reserves
        self.names_per_frame = variable_names(model, recruitment)
        self._start: RecruitmentSolver | None = None

    # ------------------------------------------------------------------ the problem
    def names(self, n_frames: int) -> list[str]:
        """Variable names over the trial: ``"<frame variable>@<frame>"``, frame after frame."""
        return [f"{v}@{k}" for k in range(n_frames) for v in self.names_per_frame]

    def _stack(self, problems: Sequence[FrameProblem]
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The frames' data stacked: (M (T, n_balanced, n_muscles): the equilibrium rows in
        activations, ``R[balanced] * strength`` as the frame-wise solver states them; tau
        (T, n_balanced) N m; strength (T, n_muscles) N)."""
        balanced = self.frame.balanced
        strength = np.array([fp.strength for fp in problems], dtype=float)
        M = np.array([fp.R[balanced] for fp in problems], dtype=float) * strength[:, None, :]
        return M, np.array([fp.tau[balanced] for fp in problems], dtype=float), strength

    def _weight_arrays(self, activation: np.ndarray | None, n_frames: int
                       ) -> tuple[np.ndarray, np.ndarray]:
        """The criterion's model per frame and muscle: (curvature, linear term), quadratic
        when ``activation`` is None, else the polynomial's expansion about it."""
        if activation is None:
            return np.full((n_frames, self.n_m), 2.0), np.zeros((n_frames, self.n_m))
        return self.frame.polynomial_weights(np.asarray(activation, dtype=float))

    def problem(self, problems: Sequence[FrameProblem], time: np.ndarray,
                activation: np.ndarray | None = None, in_forces: bool = False,
                initial: tuple[np.ndarray, float] | None = None) -> qpsolvers.Problem:
        """The trial's QP as a ``qpsolvers.Problem``: each frame's QP (the one
        ``RecruitmentSolver.qpsolvers_problem`` states, criterion model about ``activation``
        (T, n_muscles) for the polynomial criterion, quadratic when None) on the block
        diagonal, then the activation-dynamics rows (module docstring) as inequalities.
        Variables frame after frame, in activations, or with ``in_forces`` in forces (N).
        ``initial``: (activations of the frame before the first, time step to it in s): the
        first frame's activation bounds then also hold its activation dynamics."""
        problems = list(problems)
        time = np.asarray(time, dtype=float)
        if len(problems) != len(time) or len(problems) < 1:
            raise ValueError(f"trial problem: {len(problems)} frame problems for {len(time)} "
                             "frame times (one each, at least one frame)")
        return self._problem(self._stack(problems), time, activation, in_forces, initial)

    def _problem(self, stack: tuple[np.ndarray, np.ndarray, np.ndarray], time: np.ndarray,
                 activation: np.ndarray | None, in_forces: bool,
                 initial: tuple[np.ndarray, float] | None) -> qpsolvers.Problem:
        """``problem`` from the frames' stacked data (``_stack``)."""
        M, tau, strength = stack
        n_t, n_m, n = len(time), self.n_m, self.n
        n_dof = n - n_m
        pa, qa = self._weight_arrays(activation, n_t)
        scale = strength if in_forces else np.ones((n_t, n_m))
        rec = self.recruitment
        p_diag = np.hstack([pa / scale**2, np.full((n_t, n_dof), 2 * rec.reserve_weight)])
        q = np.hstack([qa / scale, np.zeros((n_t, n_dof))]).ravel()
        # equilibrium: frame t's row i is M[t, i] / scale[t] on its muscles plus its reserve
        t, i, j = np.nonzero(M)
        rows = np.concatenate([t * n_dof + i, np.arange(n_t * n_dof)])
        cols = np.concatenate([t * n + j, (np.arange(n_t)[:, None] * n + n_m
                                           + np.arange(n_dof)).ravel()])
        data = np.concatenate([M[t, i, j] / scale[t, j], np.ones(n_t * n_dof)])
        A = sp.csc_matrix((data, (rows, cols)), shape=(n_t * n_dof, n_t * n))
        # each lumbrical's force at most its finger's FDP force, frame by frame
        entries = [(k, col, sign) for k, (lu, fdps) in enumerate(self.frame.lumbricals)
                   for col, sign in [(lu, 1.0), *((f, -1.0) for f in fdps)]]
        blocks, bounds = [], []
        if entries:
            k_l, j_l, sign_l = (np.array(v) for v in zip(*entries, strict=True))
            n_l = len(self.frame.lumbricals)
            frame = np.repeat(np.arange(n_t), len(k_l))
            jj = np.tile(j_l, n_t)
            blocks.append(sp.csc_matrix(
                (np.tile(sign_l, n_t) * strength[frame, jj] / scale[frame, jj],
                 (frame * n_l + np.tile(k_l, n_t), frame * n + jj)),
                shape=(n_t * n_l, n_t * n)))
            bounds.append(np.zeros(n_t * n_l))
        rate, rate_h = self._rate_rows(time, scale)
        if rate is not None:
            blocks.append(rate)
            bounds.append(rate_h)
        G = sp.vstack(blocks, format="csc") if blocks else None
        lb = np.full((n_t, n), -np.inf)
        ub = np.full((n_t, n), np.inf)
        lb[:, :n_m] = self.frame._min_activation * scale
        ub[:, :n_m] = scale
        lb, ub = lb.ravel(), ub.ravel()
        if initial is not None:
            a_before, dt = initial
            e_a, e_d = activation_rate_factors(np.array([dt]), rec.activation_time_constants_s)
            lb[:n_m] = np.maximum(lb[:n_m], a_before * e_d[0] * scale[0])
            ub[:n_m] = np.minimum(ub[:n_m], (1.0 - (1.0 - a_before) * e_a[0]) * scale[0])
            ub[:n_m] = np.maximum(ub[:n_m], lb[:n_m])  # rounding only
        return qpsolvers.Problem(sp.diags(p_diag.ravel()).tocsc(), q, G,
                                 np.concatenate(bounds) if bounds else None, A,
                                 tau.ravel().copy(), lb, ub)

    def _rate_rows(self, time: np.ndarray, scale: np.ndarray
                   ) -> tuple[sp.csc_matrix | None, np.ndarray]:
        """The activation-dynamics rows in G x <= h form: for each frame pair and muscle,
        a_{t+1} - e_a a_t <= 1 - e_a (rise) and -(a_{t+1} - e_d a_t) <= 0 (decay); the
        variables are a * ``scale`` (T, n_muscles)."""
        n_t, n_m, n = len(time), self.n_m, self.n
        if n_t < 2:
            return None, np.zeros(0)
        e_a, e_d = activation_rate_factors(np.diff(time),
                                           self.recruitment.activation_time_constants_s)
        t = np.repeat(np.arange(n_t - 1), n_m)
        m = np.tile(np.arange(n_m), n_t - 1)
        blocks, bounds = [], []
        for e, sign, h0 in ((e_a, 1.0, 1.0 - e_a), (e_d, -1.0, np.zeros_like(e_d))):
            if not np.any(e > 0):  # a time constant of 0: no limit
                continue
            k = np.arange(len(t))
            data = np.concatenate([sign / scale[t + 1, m], -sign * e[t] / scale[t, m]])
            cols = np.concatenate([(t + 1) * n + m, t * n + m])
            blocks.append(sp.csc_matrix((data, (np.concatenate([k, k]), cols)),
                                        shape=(len(t), n_t * n)))
            bounds.append(np.repeat(h0, n_m))
        if not blocks:
            return None, np.zeros(0)
        return sp.vstack(blocks, format="csc"), np.concatenate(bounds)

    # ------------------------------------------------------------------ solving
    def solve(self, problems: Sequence[FrameProblem], time: np.ndarray) -> TrialSolution:
        """Solve the trial (module docstring); each frame's ``FrameSolution`` as the
        frame-wise solver makes it (reserves from the leftover, statuses, messages), without
        warnings (``hand_elbow.results.warn_frames`` sums them up for the trial). With
        ``Recruitment.window_frames`` the trial is solved in overlapping windows
        (``windows``)."""
        start = _time.perf_counter()
        problems, rec = list(problems), self.recruitment
        time = np.asarray(time, dtype=float)
        n_t = len(problems)
        if len(time) != n_t or n_t < 1:
            raise ValueError(f"trial: {n_t} frame problems for {len(time)} frame times (one "
                             "each, at least one frame)")
        frames: list[FrameSolution] = []
        used, iterations, solver_iterations, kkt, notes = set(), 0, 0, 0.0, []
        qp_objective, converged = 0.0, True
        initial: tuple[np.ndarray, float] | None = None
        for first, stop, keep in windows(n_t, rec.window_frames):
            part = self._solve_range(problems[first:stop], time[first:stop], initial)
            x, solver, its, solver_its, part_kkt, change, part_objective = part
            used.add(solver)
            iterations, solver_iterations = iterations + its, solver_iterations + solver_its
            kkt = max(kkt, part_kkt) if np.isfinite(part_kkt) else math.nan
            if x is None:
                frames += [self._failed(problems[k], k, solver) for k in range(first, keep)]
                notes.append(f"no QP solution for frames {first}-{keep - 1} (last solver "
                             f"tried: {solver})")
                converged, initial, qp_objective = False, None, math.nan
                continue
            qp_objective += part_objective
            note = ""
            if change >= rec.tolerance * 10:
                converged = False
                note = (f"the polynomial criterion did not converge in {rec.max_iterations} "
                        f"iterations over frames {first}-{stop - 1} (last change of "
                        f"activation {change:.3g}, tolerance {10 * rec.tolerance:.3g})")
                notes.append(note)
            frames += [self.frame.frame_solution(problems[k], x[k - first], its, solver, k, note)
                       for k in range(first, keep)]
            if keep < n_t:
                initial = (frames[-1].activation, float(time[keep] - time[keep - 1]))
        if rec.window_frames and n_t > rec.window_frames:
            qp_objective = math.nan  # the windows' QPs are not the trial's
        ok = all(f.status != "failed" for f in frames)
        objective = float(sum(f.objective for f in frames)) if ok else math.nan
        return TrialSolution(frames, objective, qp_objective, "+".join(sorted(used)),
                             iterations, solver_iterations, kkt, converged,
                             _time.perf_counter() - start, "; ".join(notes), self.names(n_t))

    def _solve_range(self, problems: list[FrameProblem], time: np.ndarray,
                     initial: tuple[np.ndarray, float] | None
                     ) -> tuple[np.ndarray | None, str, int, int, float, float, float]:
        """One QP (or the polynomial criterion's sequence) over consecutive frames, starting
        from ``initial`` (the activations of the frame before and the time step to it, s) or
        free. Returns (activations (T, n_muscles) or None, the solver of the last answer, QPs,
        the trial solver's own iterations, KKT violation (NaN for Clarabel), last change of
        activation, the last QP's objective)."""
        rec, n_t, n_m, n = self.recruitment, len(problems), self.n_m, self.n
        stack = self._stack(problems)
        qp = self._problem(stack, time, None, False, initial)
        engine = self._engine(problems, stack[0], qp)
        x, used, kkt = engine.solve()
        if x is None and used != FALLBACK:
            x, used, kkt = _clarabel(qp, rec.tolerance), FALLBACK, math.nan
        iterations, change = 1, 0.0
        if x is not None and rec.criterion == "polynomial":
            for _ in range(rec.max_iterations):
                a_prev = x.reshape(n_t, n)[:, :n_m]
                qp = self._problem(stack, time, a_prev, False, initial)
                engine.update_objective(qp.P.diagonal(), qp.q)
                x_new, used, kkt = engine.solve()
                if x_new is None and used != FALLBACK:
                    x_new, used, kkt = _clarabel(qp, rec.tolerance), FALLBACK, math.nan
                iterations += 1
                if x_new is None:
                    x = None
                    break
                change = float(np.max(np.abs(x_new.reshape(n_t, n)[:, :n_m] - a_prev)))
                x = x_new
                if change < rec.tolerance * 10:
                    break
        if x is None:
            return None, used, iterations, engine.iterations, math.nan, change, math.nan
        objective = float(0.5 * x @ (qp.P @ x) + qp.q @ x)
        return (x.reshape(n_t, n)[:, :n_m], used, iterations, engine.iterations, kkt, change,
                objective)

    def _engine(self, problems: list[FrameProblem], M: np.ndarray, qp: qpsolvers.Problem
                ) -> _Osqp | _Banded | _Clarabel:
        """The ``Recruitment.trial_solver`` set up on the trial's QP (in activations)."""
        rec = self.recruitment
        if rec.trial_solver == "clarabel":
            return _Clarabel(qp, rec.tolerance)
        P, q, A, lo, hi = _osqp_form(qp)
        if rec.trial_solver == "osqp":
            return _Osqp(P, q, A, lo, hi, rec.tolerance)
        if self._start is None:  # the frame-wise quadratic optimum: the interior point's start
            self._start = RecruitmentSolver(self.model, dataclasses.replace(
                rec, criterion="quadratic", horizon="frame"))
        start = np.array([self._start.solve(fp, k, warn=False).activation
                          for k, fp in enumerate(problems)])
        return _Banded(qp, (P, q, A, lo, hi), M, start, rec.tolerance)

    def _failed(self, fp: FrameProblem, k: int, used: str) -> FrameSolution:
        free_torque = np.zeros(len(fp.tau))
        free_torque[self.frame.free] = fp.tau[self.frame.free]
        return FrameSolution(np.zeros(self.n_m), np.zeros(self.n_m), fp.tau - free_torque,
                             free_torque, "failed", math.nan, 0, used,
                             f"frame {k}: no QP solution for the trial (last solver tried: "
                             f"{used}); the reserves carry the load")


def windows(n_frames: int, window_frames: int) -> list[tuple[int, int, int]]:
    """The windows of a trial of ``n_frames``: (first, stop, keep) frame indices; frames
    first..stop-1 are solved together and first..keep-1 kept. Each window but the last keeps
    all but its last quarter (``window_frames // 4`` frames), which the next window solves
    again starting from the last kept frame's activations. ``window_frames`` 0: one window."""
    if window_frames <= 0 or n_frames <= window_frames:
        return [(0, n_frames, n_frames)]
    step = window_frames - window_frames // 4
    out, first = [], 0
    while first < n_frames:
        stop = min(first + window_frames, n_frames)
        keep = n_frames if stop == n_frames else first + step
        out.append((first, stop, keep))
        first = keep
    return out


def _osqp_form(qp: qpsolvers.Problem) -> tuple[sp.csc_matrix, np.ndarray, sp.csc_matrix,
                                               np.ndarray, np.ndarray]:
    """(P, q, A, l, u) of l <= A x <= u: the equalities, the inequalities, then one row per
    variable with a finite bound."""
    n = len(qp.q)
    bounded = np.flatnonzero(np.isfinite(qp.lb) | np.isfinite(qp.ub))
    eye = sp.csc_matrix((np.ones(len(bounded)), (np.arange(len(bounded)), bounded)),
                        shape=(len(bounded), n))
    blocks, lo, hi = [qp.A], [qp.b], [qp.b]
    if qp.G is not None:
        blocks.append(qp.G)
        lo.append(np.full(qp.G.shape[0], -np.inf))
        hi.append(qp.h)
    blocks.append(eye)
    lo.append(qp.lb[bounded])
    hi.append(qp.ub[bounded])
    return (sp.csc_matrix(qp.P), np.asarray(qp.q, float), sp.vstack(blocks, format="csc"),
            np.concatenate(lo), np.concatenate(hi))


class _Osqp:
    """OSQP set up once on the trial's (P, q, A, l, u); ``solve`` runs to ``OSQP_ACCURACY``
    from the last answer (warm start), polishes, and accepts the answer only if its KKT
    certificate holds to ``tolerance``; ``update_objective`` changes the diagonal of P and q
    only (the polynomial criterion's sequential QPs)."""

    def __init__(self, P: sp.csc_matrix, q: np.ndarray, A: sp.csc_matrix, lo: np.ndarray,
                 hi: np.ndarray, tolerance: float) -> None:
        self.P_diag, self.q, self.A, self.lo, self.hi = P.diagonal(), q, A, lo, hi
        self.tolerance = tolerance
        self.iterations = 0
        self.solver = osqp.OSQP()
        self.solver.setup(sp.diags(self.P_diag).tocsc(), q, A, lo, hi, verbose=False,
                          eps_abs=OSQP_ACCURACY, eps_rel=OSQP_ACCURACY, polishing=True,
                          max_iter=OSQP_MAX_ITER, warm_starting=True, polish_refine_iter=10)

    def update_objective(self, p_diag: np.ndarray, q: np.ndarray) -> None:
        self.P_diag, self.q = p_diag, q
        self.solver.update(q=q, Px=p_diag)

    def solve(self) -> tuple[np.ndarray | None, str, float]:
        res = self.solver.solve(raise_error=False)
        self.iterations += int(res.info.iter)
        if res.x is None or not np.all(np.isfinite(res.x)):
            return None, "osqp", math.nan
        x, y = np.asarray(res.x, dtype=float), np.asarray(res.y, dtype=float)
        kkt = kkt_violation(self.P_diag, self.q, self.A, self.lo, self.hi, x, y)
        return (x, "osqp", kkt) if kkt <= self.tolerance else (None, "osqp", math.nan)


class _Banded:
    """The banded interior point (``hand_elbow.recruitment.banded_qp``) on the trial's QP in
    activations with the reserves eliminated: a frame's reserves are r = tau - M a (its
    equilibrium rows), so its cost 1/2 r'P_r r + 1/2 a'P_a a + q_a'a becomes a QP in a alone
    with Hessian P_a + M'P_r M (dense within the frame) and the bounds, lumbrical and
    activation-dynamics rows as they are. Frames couple only through the dynamics rows, one
    frame apart, so the Newton matrices are banded with half-bandwidth n_muscles. Starts from
    ``start`` (T, n_muscles), then from its last answer (the polynomial criterion); an answer
    is accepted only if the KKT certificate of the full QP (reserves and equilibrium
    multipliers recovered) holds to ``tolerance``."""

    def __init__(self, qp: qpsolvers.Problem, osqp_form: tuple, M: np.ndarray,
                 start: np.ndarray, tolerance: float) -> None:
        n_t, n_dof, n_m = M.shape
        n = n_m + n_dof
        self.shape, self.M, self.tau = (n_t, n_m, n_dof), M, qp.b.reshape(n_t, n_dof)
        self.form, self.tolerance, self.iterations = osqp_form, tolerance, 0
        columns = np.arange(n_t)[:, None] * n
        self.muscles = (columns + np.arange(n_m)).ravel()
        self.reserves = (columns + n_m + np.arange(n_dof)).ravel()
        p_diag = qp.P.diagonal()
        if np.any(qp.q[self.reserves] != 0):
            raise ValueError("banded trial QP: reserves with a linear cost")
        self.p_reserve = p_diag[self.reserves].reshape(n_t, n_dof)
        # The band of M'P_r M in LAPACK's upper storage, built column by column (the storage's
        # contiguous direction): column p of frame t holds H_t[i, p], i <= p, in rows
        # n_m - p + i. Frames go in chunks: one batched product and one gather per chunk
        # (per-frame or per-column loops, or one product over the whole trial, were 10x slower).
        columns = np.empty((n_t, n_m * (n_m + 1)))
        columns.fill(0.0)
        p, i = np.tril_indices(n_m)
        source, target = p * n_m + i, p * (n_m + 1) + n_m - p + i
        weighted = M * self.p_reserve[:, :, None]
        for first in range(0, n_t, BAND_CHUNK_FRAMES):
            part = slice(first, min(n_t, first + BAND_CHUNK_FRAMES))
            blocks = np.matmul(weighted[part].transpose(0, 2, 1), M[part])
            columns[part][:, target] = blocks.reshape(len(blocks), -1)[:, source]
        self._base = columns.reshape(n_t * n_m, n_m + 1).T  # Fortran-ordered (n_m + 1, T n_m)
        lb, ub = qp.lb[self.muscles], qp.ub[self.muscles]
        # All rows: the lower bounds, the upper bounds, then the general rows (lumbrical and
        # activation dynamics). The rows with a positive right-hand side at the start (the
        # upper bounds, the rise limits) seldom bind at the activations of ordinary motions;
        # they are left out of the first solve, and put back (all rows, solved again from
        # there) only if its answer breaks one of them. An answer that keeps them is the full
        # problem's optimum with zero multipliers on them, which the certificate then checks.
        eye = sp.identity(n_t * n_m, format="csr")
        general = sp.csr_matrix(qp.G)[:, self.muscles] if qp.G is not None else None
        self.G_all = sp.vstack([-eye, eye] + ([general] if general is not None else []),
                               format="csr")
        self.h_all = np.concatenate([-lb, ub] + ([qp.h] if general is not None else []))
        n_a = n_t * n_m
        self.kept = np.ones(len(self.h_all), dtype=bool)
        self.kept[n_a:] = self.h_all[n_a:] <= 0
        self.x = np.clip(start.ravel(), lb, ub)
        self.qp = self._qp(self.kept)
        self.update_objective(p_diag, qp.q)

    def _qp(self, kept: np.ndarray) -> BandedQP:
        """The banded QP over the rows ``kept`` (its objective set by ``update_objective``)."""
        n_t, n_m, _ = self.shape
        return BandedQP(self._base, self._hess_matvec, np.zeros(n_t * n_m), self.G_all[kept],
                        self.h_all[kept])

    def update_objective(self, p_diag: np.ndarray, q: np.ndarray) -> None:
        """A new criterion model (the muscles' diagonal curvature and linear term)."""
        n_t, n_m, _ = self.shape
        self.p_muscle = p_diag[self.muscles].reshape(n_t, n_m)
        self.form = (p_diag, q, *self.form[2:])
        weighted_tau = self.p_reserve * self.tau
        c = q[self.muscles].reshape(n_t, n_m) - np.einsum("tki,tk->ti", self.M, weighted_tau)
        self.qp.c, self.qp.h_diagonal = c.ravel(), self.p_muscle.ravel()
        self.qp.constant = 0.5 * float(np.sum(weighted_tau * self.tau))

    def _hess_matvec(self, x: np.ndarray) -> np.ndarray:
        n_t, n_m, _ = self.shape
        a = x.reshape(n_t, n_m)
        pulls = np.einsum("tkj,tj->tk", self.M, a) * self.p_reserve
        return (self.p_muscle * a + np.einsum("tki,tk->ti", self.M, pulls)).ravel()

    def solve(self) -> tuple[np.ndarray | None, str, float]:
        result = self.qp.solve(self.x, tolerance=self.tolerance, interior=BANDED_INTERIOR)
        self.iterations += result.iterations
        if result.status == "solved" and not self.kept.all():
            left_out = ~self.kept
            broken = self.G_all[left_out] @ result.x - self.h_all[left_out]
            if np.any(broken > self.tolerance * (1.0 + np.abs(self.h_all[left_out]))):
                self.kept[:] = True  # all rows, from the answer found
                objective = (self.qp.c, self.qp.h_diagonal, self.qp.constant)
                self.qp = self._qp(self.kept)
                self.qp.c, self.qp.h_diagonal, self.qp.constant = objective
                result = self.qp.solve(result.x, tolerance=self.tolerance,
                                       interior=BANDED_INTERIOR)
                self.iterations += result.iterations
        if result.status != "solved":
            return None, "banded", math.nan
        self.x = result.x
        z = np.zeros(len(self.h_all))
        z[self.kept] = result.z
        n_t, n_m, n_dof = self.shape
        a = result.x.reshape(n_t, n_m)
        reserve = self.tau - np.einsum("tkj,tj->tk", self.M, a)
        x = np.empty(n_t * (n_m + n_dof))
        x[self.muscles], x[self.reserves] = result.x, reserve.ravel()
        # multipliers in the OSQP form's rows: equilibrium (-P_r r: stationarity in r), the
        # general rows, then the muscles' bounds (upper minus lower)
        n_a = n_t * n_m
        y = np.concatenate([-(self.p_reserve * reserve).ravel(), z[2 * n_a:],
                            z[n_a:2 * n_a] - z[:n_a]])
        p_diag, q, A, lo, hi = self.form
        kkt = kkt_violation(p_diag, q, A, lo, hi, x, y)
        return (x, "banded", kkt) if kkt <= self.tolerance else (None, "banded", math.nan)


class _Clarabel:
    """Clarabel as the trial solver (``Recruitment.trial_solver="clarabel"``)."""

    def __init__(self, qp: qpsolvers.Problem, tolerance: float) -> None:
        self.qp, self.tolerance, self.iterations = qp, tolerance, 0

    def update_objective(self, p_diag: np.ndarray, q: np.ndarray) -> None:
        self.qp = qpsolvers.Problem(sp.diags(p_diag).tocsc(), q, self.qp.G, self.qp.h,
                                    self.qp.A, self.qp.b, self.qp.lb, self.qp.ub)

    def solve(self) -> tuple[np.ndarray | None, str, float]:
        return _clarabel(self.qp, self.tolerance), FALLBACK, math.nan


def _clarabel(qp: qpsolvers.Problem, tolerance: float) -> np.ndarray | None:
    """The exact fallback: Clarabel (interior point) on the same sparse problem."""
    sol = qpsolvers.solve_problem(qp, solver=FALLBACK, **solver_accuracy(FALLBACK, tolerance),
                                  **FALLBACK_OPTIONS)
    return np.asarray(sol.x, dtype=float) if sol.found else None


def motion_problems(model: Model, motion: Motion, recruitment: Recruitment,
                    external_forces: list[ExternalForce] | None = None,
                    cutoff_hz: float | None = None) -> list[FrameProblem]:
    """Every frame's ``FrameProblem`` of ``motion`` (its DOFs set on the model's, the others
    zero; derivatives by ``Motion.derivatives(cutoff_hz)``; the trunk's effective gravity
    ``motion.gravity`` where it has one), as ``he.replay`` builds them."""
    q, qd, qdd = motion.on_dofs(model.dofs, cutoff_hz)
    loads = checked_loads(external_forces, len(motion.time))
    solver = RecruitmentSolver(model, recruitment)
    dynamics = solver.dynamics
    out = []
    for k in range(len(motion.time)):
        if motion.gravity is not None:
            dynamics.mj.opt.gravity[:] = motion.gravity[k]
        out.append(build_frame(model, dynamics, recruitment, q[k], qd[k], qdd[k], loads, k))
    return out


def trial_problem(model: Model, motion: Motion, recruitment: Recruitment | None = None,
                  external_forces: list[ExternalForce] | None = None,
                  cutoff_hz: float | None = None) -> qpsolvers.Problem:
    """``he.recruitment.trial_problem``: the whole-trial QP of ``motion`` (module docstring)
    as a ``qpsolvers.Problem`` over the variables ``problem.names``: frame after frame, each
    frame's variables as ``frame_problem`` names them with ``@<frame>`` (``"FDS2@17"``: the
    force in N of element FDS2 in frame 17; ``"reserve_wrist_flexion@17"``: that reserve in
    N m), equilibrium as equalities, 0 <= f <= N as bounds, the lumbrical and activation-
    dynamics rows as inequalities. Its optimum's forces are ``he.replay(model, motion,
    Recruitment(horizon="trial", ...))``'s ``Results.muscle_force`` (to the solver's
    accuracy; the replay recomputes the reserves from the muscles' leftover). For
    ``polynomial`` it is the QP of the converged last sequential iterate (the trial is solved
    to find it). ``recruitment`` default ``Recruitment(horizon="trial")``; its horizon and
    window length are not consulted (this is the whole trial's problem)."""
    recruitment = Recruitment(horizon="trial") if recruitment is None else recruitment
    recruitment = dataclasses.replace(recruitment, window_frames=0)
    solver = TrialSolver(model, recruitment)
    problems = motion_problems(model, motion, recruitment, external_forces, cutoff_hz)
    activation = None
    if recruitment.criterion == "polynomial":
        solution = solver.solve(problems, motion.time)
        if not solution.converged:
            warnings.warn(solution.message, ReservesWarning, stacklevel=2)
        activation = solution.activation
        activation = None if not np.all(np.isfinite(activation)) else activation
        if activation is None:
            raise ValueError("trial_problem: the trial has no solution to expand the "
                             "polynomial criterion about")
    problem = solver.problem(problems, motion.time, activation, in_forces=True)
    problem.names = solver.names(len(problems))
    return problem


def solve_trial(model: Model, problems: Sequence[FrameProblem], time: np.ndarray,
                recruitment: Recruitment) -> TrialSolution:
    """Whole-trial recruitment of the frames ``problems`` at ``time`` (s) (``TrialSolver``)."""
    return TrialSolver(model, recruitment).solve(problems, time)
