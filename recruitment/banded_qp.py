"""A primal-dual interior-point method for convex QPs whose Newton matrices are banded.

    minimize 1/2 x'Hx + c'x  subject to  G x <= h

with H symmetric positive definite and H + G'DG banded (half-bandwidth ``kd``) for every
positive diagonal D: the shape of a trial's recruitment problem, where each frame couples only
to the next (``hand_elbow.recruitment.trial``). Each Newton system is one banded Cholesky
factorisation (LAPACK ``dpbtrf``: about n kd^2 operations, linear in the trial's length) and two
banded solves, so the cost grows linearly with the number of frames, where a general sparse
factorisation of the same problem fills in (Clarabel with QDLDL takes about 7 s for 200
frames; the README's trial-recruitment block times this solver).

The method is Mehrotra's predictor-corrector (Mehrotra 1992; Nocedal & Wright 2006, sec. 16.6)
with one step length for primal and dual variables, started from the framewise optimum pushed
into the interior. It stops when the scaled primal and dual residuals and the average
complementarity ``s'z / m`` are below ``tolerance``; the caller checks the answer
independently (``hand_elbow.recruitment.solver.kkt_violation``).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.linalg import lapack

STEP_TO_BOUNDARY = 0.99  # fraction of the step to the boundary of s, z >= 0


@dataclass
class BandedQPResult:
    """``x`` the primal solution, ``z`` (>= 0) the multipliers of ``G x <= h`` and ``s``
    (>= 0) its slacks; ``status`` ``"solved"``, ``"max_iterations"`` or ``"failed"`` (a Newton
    matrix was not positive definite, or a step collapsed); ``iterations`` (Newton steps);
    ``message`` (why not solved)."""

    x: np.ndarray
    z: np.ndarray
    s: np.ndarray
    status: str
    iterations: int
    message: str = ""


class BandedQP:
    """The QP (module docstring) with H given as its upper band in LAPACK storage
    (``h_band[kd + i - j, j] = H[i, j]`` for ``j - kd <= i <= j``) and a product
    ``hess_matvec(x) = H x`` (cheaper from H's own structure than from its band); ``G`` sparse;
    ``constant`` is added to the objective (the stopping test compares the duality gap with
    the objective's size); ``h_diagonal``, if given, is added to the band's diagonal (H is
    then band + diag(h_diagonal)). The objective (``c``, ``constant``, ``h_diagonal``,
    ``hess_matvec``) may be changed between solves; the constraints may not.
    Raises ``ValueError`` if a row of G couples variables farther apart than ``kd``."""

    def __init__(self, h_band: np.ndarray, hess_matvec: Callable[[np.ndarray], np.ndarray],
                 c: np.ndarray, G: sp.spmatrix, h: np.ndarray, constant: float = 0.0,
                 h_diagonal: np.ndarray | None = None) -> None:
        self.kd = h_band.shape[0] - 1
        self.n = h_band.shape[1]
        self.h_band, self.hess_matvec = np.asfortranarray(h_band), hess_matvec
        self.c, self.h = np.asarray(c, dtype=float), np.asarray(h, dtype=float)
        self.constant = float(constant)
        self.h_diagonal = h_diagonal
        self.G = sp.csr_matrix(G)
        self.G.sum_duplicates()
        self.GT = self.G.T.tocsr()
        if self.G.shape != (len(self.h), self.n) or len(self.c) != self.n:
            raise ValueError(f"banded QP: G is {self.G.shape}, h has {len(self.h)} rows, c "
                             f"{len(self.c)} and H {self.n} columns")
        self._work: np.ndarray | None = None
        self._pattern()

    def _pattern(self) -> None:
        """Where each row's contribution d_r g_r g_r' to G'DG lands in the band: for every
        pair of a row's nonzeros, the flat band position and the product of the two
        coefficients."""
        G, kd = self.G, self.kd
        counts = np.diff(G.indptr)
        rows_of, positions, coefs = [], [], []
        for count in np.unique(counts[counts > 0]):
            rows = np.flatnonzero(counts == count)
            start = G.indptr[rows][:, None] + np.arange(count)
            cols, vals = G.indices[start], G.data[start]
            for a, b in itertools.combinations_with_replacement(range(count), 2):
                i, j = np.minimum(cols[:, a], cols[:, b]), np.maximum(cols[:, a], cols[:, b])
                if np.any(j - i > kd):
                    raise ValueError(f"banded QP: a constraint row couples variables "
                                     f"{int(np.max(j - i))} apart, more than the band "
                                     f"({kd})")
                rows_of.append(rows)
                positions.append((kd + i - j) + j * (kd + 1))  # Fortran order
                coefs.append(vals[:, a] * vals[:, b])
        positions = np.concatenate(positions) if positions else np.zeros(0, dtype=int)
        self._targets, self._target_of = np.unique(positions, return_inverse=True)
        self._pair_rows = np.concatenate(rows_of) if rows_of else np.zeros(0, dtype=int)
        self._pair_coefs = np.concatenate(coefs) if coefs else np.zeros(0)

    def newton_matrix(self, d: np.ndarray) -> np.ndarray:
        """The band of H + G' diag(d) G, in a work array that the next call overwrites."""
        if self._work is None:
            self._work = np.empty_like(self.h_band, order="F")
        band = self._work  # reused: a fresh array of this size costs its page faults each time
        np.copyto(band, self.h_band)
        if self.h_diagonal is not None:
            band[self.kd] += self.h_diagonal
        added = np.bincount(self._target_of, weights=d[self._pair_rows] * self._pair_coefs,
                            minlength=len(self._targets))
        band.reshape(-1, order="F")[self._targets] += added
        return band

    def solve(self, x0: np.ndarray, tolerance: float = 1e-9, max_iterations: int = 60,
              interior: float = 1e-3) -> BandedQPResult:
        """Run from ``x0`` (any point): the slacks start at h - G x0 raised to at least
        ``interior``, the multipliers at ``interior`` / slack, at least ``interior``; stop when
        the primal residual (relative to 1 + max |h|), the dual residual (relative to the
        largest of its terms) and the duality gap s'z (relative to 1 + |objective|) are below
        ``tolerance``, or after ``max_iterations`` Newton steps."""
        G, GT, h, c = self.G, self.GT, self.h, self.c
        m = len(h)
        if m == 0:
            raise ValueError("banded QP: no inequality rows (use a linear solve)")
        x = np.array(x0, dtype=float)
        s = np.maximum(h - G @ x, interior)
        z = np.maximum(interior / s, interior)
        scale_p = 1.0 + float(np.max(np.abs(h)))
        message, status = "", "max_iterations"
        for iteration in range(max_iterations + 1):
            Hx = self.hess_matvec(x)
            GTz = GT @ z
            r_d = Hx + c + GTz
            r_p = G @ x + s - h
            gap = float(s @ z)
            mu = gap / m
            objective = 0.5 * float(x @ Hx) + float(c @ x) + self.constant
            scale_d = 1.0 + max(float(np.max(np.abs(GTz))), float(np.max(np.abs(Hx + c))))
            if not (np.isfinite(scale_d) and np.isfinite(gap) and np.all(np.isfinite(r_p))):
                return BandedQPResult(x, z, s, "failed", iteration,
                                      "interior point: non-finite values")
            if (np.max(np.abs(r_p)) <= tolerance * scale_p
                    and np.max(np.abs(r_d)) <= tolerance * scale_d
                    and gap <= tolerance * (1.0 + abs(objective))):
                status = "solved"
                break
            if iteration == max_iterations:
                message = (f"interior point: not converged in {max_iterations} iterations "
                           f"(primal {np.max(np.abs(r_p)) / scale_p:.2g}, dual "
                           f"{np.max(np.abs(r_d)) / scale_d:.2g}, gap {gap:.2g})")
                break
            band, info = lapack.dpbtrf(self.newton_matrix(z / s), lower=0, overwrite_ab=1)
            if info != 0:
                return BandedQPResult(x, z, s, "failed", iteration,
                                      f"interior point: Newton matrix not positive definite "
                                      f"(LAPACK dpbtrf info {info})")
            dx, ds, dz = self._direction(band, s, z, r_d, r_p, s * z)
            alpha = _step(s, ds, z, dz, 1.0)
            mu_aff = float((s + alpha * ds) @ (z + alpha * dz)) / m
            sigma = (mu_aff / mu) ** 3 if mu > 0 else 0.0
            dx, ds, dz = self._direction(band, s, z, r_d, r_p, s * z + ds * dz - sigma * mu)
            alpha = _step(s, ds, z, dz, STEP_TO_BOUNDARY)
            if alpha < 1e-12:
                return BandedQPResult(x, z, s, "failed", iteration,
                                      "interior point: the step collapsed")
            x, s, z = x + alpha * dx, s + alpha * ds, z + alpha * dz
        return BandedQPResult(x, z, s, status, iteration, message)

    def _direction(self, factor: np.ndarray, s: np.ndarray, z: np.ndarray, r_d: np.ndarray,
                   r_p: np.ndarray, r_c: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The Newton direction (dx, ds, dz) for the residuals r_d = Hx + c + G'z,
        r_p = Gx + s - h and r_c (the complementarity target s z - sigma mu, with the
        corrector's term), from the Cholesky ``factor`` of H + G' diag(z/s) G."""
        rhs = -r_d - self.GT @ ((z * r_p - r_c) / s)
        dx, _ = lapack.dpbtrs(factor, rhs, lower=0)
        ds = -r_p - self.G @ dx
        return dx, ds, (-r_c - z * ds) / s


def _step(s: np.ndarray, ds: np.ndarray, z: np.ndarray, dz: np.ndarray, fraction: float
          ) -> float:
    """The longest step (at most 1) that keeps s + a ds and z + a dz >= (1 - fraction) of
    their current values."""
    alpha = 1.0
    for v, dv in ((s, ds), (z, dz)):
        neg = dv < 0
        if np.any(neg):
            alpha = min(alpha, fraction * float(np.min(-v[neg] / dv[neg])))
    return alpha if math.isfinite(alpha) else 0.0
