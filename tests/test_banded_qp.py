"""The banded interior-point QP solver (``hand_elbow.recruitment.banded_qp``), against
Clarabel on random problems of a trial's shape."""

from __future__ import annotations

import numpy as np
import pytest
import qpsolvers
import scipy.sparse as sp

from hand_elbow.recruitment.banded_qp import BandedQP


def _random_trial_qp(seed: int, n_t: int = 8, n: int = 5):
    """A random strictly convex QP of a trial's shape: dense SPD blocks per frame, bounds,
    one dense row per frame and rows coupling each variable to itself one frame later."""
    rng = np.random.default_rng(seed)
    blocks = []
    for _ in range(n_t):
        B = rng.standard_normal((n, n))
        blocks.append(B @ B.T + 0.5 * np.eye(n))
    H = sp.block_diag(blocks).toarray()
    N = n_t * n
    c = rng.standard_normal(N)
    eye = np.eye(N)
    coupling = np.zeros(((n_t - 1) * n, N))
    for k in range(coupling.shape[0]):  # x_{t+1, j} >= 0.8 x_{t, j}
        coupling[k, k], coupling[k, k + n] = 0.8, -1.0
    frame_rows = np.zeros((n_t, N))
    for t in range(n_t):  # sum of a frame's variables <= 1
        frame_rows[t, t * n:(t + 1) * n] = 1.0
    G = np.vstack([-eye, eye, coupling, frame_rows])
    h = np.concatenate([np.zeros(N), np.full(N, 2.0), np.zeros(len(coupling)), np.ones(n_t)])
    return H, c, G, h, n


def _upper_band(H: np.ndarray, kd: int) -> np.ndarray:
    n = len(H)
    band = np.zeros((kd + 1, n))
    for j in range(n):
        for i in range(max(0, j - kd), j + 1):
            band[kd + i - j, j] = H[i, j]
    return band


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_random_banded_qps_match_clarabel(seed):
    H, c, G, h, n = _random_trial_qp(seed)
    qp = BandedQP(_upper_band(H, n), lambda x: H @ x, c, sp.csr_matrix(G), h)
    result = qp.solve(np.zeros(len(c)), tolerance=1e-10)
    assert result.status == "solved", result.message
    reference = qpsolvers.solve_qp(sp.csc_matrix(H), c, sp.csc_matrix(G), h, solver="clarabel",
                                   tol_gap_abs=1e-11, tol_gap_rel=1e-11, tol_feas=1e-11)
    assert np.max(np.abs(result.x - reference)) < 1e-6
    assert np.all(G @ result.x <= h + 1e-9)
    # the multipliers certify the answer: stationarity and complementarity
    assert np.max(np.abs(H @ result.x + c + G.T @ result.z)) < 1e-7
    assert np.all(result.z >= 0) and np.max(result.z * (h - G @ result.x)) < 1e-8


def test_a_diagonal_split_between_band_and_h_diagonal_is_the_same_problem():
    H, c, G, h, n = _random_trial_qp(3)
    d = np.full(len(c), 0.7)
    whole = BandedQP(_upper_band(H + np.diag(d), n), lambda x: (H + np.diag(d)) @ x, c,
                     sp.csr_matrix(G), h).solve(np.zeros(len(c)), tolerance=1e-10)
    split = BandedQP(_upper_band(H, n), lambda x: (H + np.diag(d)) @ x, c, sp.csr_matrix(G), h,
                     h_diagonal=d).solve(np.zeros(len(c)), tolerance=1e-10)
    assert np.max(np.abs(whole.x - split.x)) < 1e-8


def test_rows_wider_than_the_band_and_infeasible_problems_are_refused():
    H, c, G, h, n = _random_trial_qp(4)
    with pytest.raises(ValueError, match="band"):
        BandedQP(_upper_band(H, n - 2), lambda x: H @ x, c, sp.csr_matrix(G), h)
    # x_0 <= -1 with x_0 >= 0: no solution, never reported as solved
    G_bad = np.vstack([G, np.eye(len(c))[:1]])
    h_bad = np.concatenate([h, [-1.0]])
    result = BandedQP(_upper_band(H, n), lambda x: H @ x, c, sp.csr_matrix(G_bad),
                      h_bad).solve(np.zeros(len(c)), max_iterations=40)
    assert result.status != "solved"
