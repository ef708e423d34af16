"""``he.Recruitment``: the criterion, constraints and solver of the load-sharing problem."""

from __future__ import annotations

import functools
import warnings
from dataclasses import dataclass, field

from hand_elbow.checks import check_choice, check_number

CRITERIA = ("quadratic", "polynomial", "minmax")
HORIZONS = ("frame", "trial")
TRIAL_SOLVERS = ("banded", "osqp", "clarabel")
STRENGTH_MODELS = ("simple", "hill")
STRENGTHS = STRENGTH_MODELS  # the former name
# DOFs not balanced by muscles by default: the torque-driven shoulder (and its girdle's
# translations, ``ModelConfig(shoulder="girdle")``), and joints whose load the
# articulation itself carries until their own models exist (the varus/valgus DOF; the
# nearly immobile finger CMC joints).
DEFAULT_FREE_DOFS = ("shoulder_girdle_elevation", "shoulder_girdle_protraction",
                     "shoulder_elevation_plane", "shoulder_elevation", "shoulder_rotation",
                     "elbow_valgus", *(f"cmc{d}_{m}" for d in (2, 3, 4, 5)
                                       for m in ("flexion", "deviation")))


@dataclass(frozen=True)
class Recruitment:
    """How muscle forces are found (see ``hand_elbow.recruitment``).

    criterion: ``"quadratic"``, ``"polynomial"`` (with ``power`` > 1) or ``"minmax"``;
    strength_model: how a muscle's maximal force is found in a frame: ``"simple"`` (constant,
    ``Model.strength`` in N) or ``"hill"`` (``Model.strength`` times MuJoCo's
    force-length-velocity curves at the frame's muscle length and velocity). ``strength=`` is
    its former name, a deprecated keyword and attribute (DeprecationWarning);
    reserve_weight: cost per (N m)^2 of a reserve torque;
    free_dofs: DOFs carried by ideal torques, not balanced by the muscles (those absent from
    the model are ignored);
    solver: ``"daqp"`` (the default: DAQP's dual active-set method through its own interface,
    one workspace per trial, each frame starting from the previous frame's active set), or
    any qpsolvers backend (``"clarabel"``, an interior-point method, is the fallback when
    DAQP fails on a frame; other solvers are used as chosen, for cross-checks). ``"osqp"`` is
    set up once per trial on the moment arms' structural pattern and updated per frame
    (values, not structure; warm start), run to 1e-3 and polished; an answer is kept only if
    its KKT certificate holds to ``tolerance``, otherwise DAQP solves the frame
    (``FrameSolution.solver`` says which did). On this model OSQP certifies only about half
    of the frames in 400 iterations, which is why DAQP is the default;
    tolerance: solver accuracy and the polynomial iteration's stopping change of activation;
    max_iterations: the most sequential QPs of the polynomial criterion after the quadratic
    start; a frame whose activations still change by more than 10 x ``tolerance`` after them
    has the status ``"not_converged"`` (``FrameSolution``);
    min_activation: lower bounds on the activation of named muscle elements (e.g. to force a
    lumbrical to work, as in the original work's demonstration);
    horizon: ``"frame"`` (each frame on its own, static optimization) or ``"trial"`` (one QP
    over all frames of a trial, coupled by first-order activation dynamics:
    ``hand_elbow.recruitment.trial``; quadratic and polynomial criteria; ``solver`` is not
    consulted, ``trial_solver`` is);
    activation_time_constants_s: (activation, deactivation) time constants in s of those
    dynamics (0 lifts that limit); used with ``horizon="trial"`` only;
    window_frames: with ``horizon="trial"``, 0 (one QP over the whole trial) or the length in
    frames of overlapping windows solved one after the other, each starting from the
    activations the one before kept (``hand_elbow.recruitment.trial.windows``): faster on
    long trials (the README's trial-recruitment block measures by how much), but not the whole
    trial's exact optimum;
    trial_solver: with ``horizon="trial"``, ``"banded"`` (the default: an interior-point
    method whose Newton systems are banded Cholesky factorisations, linear in the trial's
    length: ``hand_elbow.recruitment.banded_qp``), ``"osqp"`` (set up once, warm-started,
    polished; slow to converge on this problem) or ``"clarabel"``. Every answer but
    Clarabel's must pass the trial's KKT certificate to ``tolerance``; Clarabel solves the
    trials that do not (``TrialSolution.solver`` says which answered).
    """

    criterion: str = "quadratic"
    power: float = 3.0
    strength_model: str = "simple"
    reserve_weight: float = 1e5
    free_dofs: tuple[str, ...] = field(default=DEFAULT_FREE_DOFS)
    solver: str = "daqp"
    tolerance: float = 1e-7
    max_iterations: int = 50
    minmax_epsilon: float = 1e-3
    reserve_threshold_nm: float = 1e-3
    min_activation: dict[str, float] = field(default_factory=dict)
    horizon: str = "frame"
    activation_time_constants_s: tuple[float, float] = (0.015, 0.050)
    window_frames: int = 0
    trial_solver: str = "banded"

    def __post_init__(self) -> None:
        check_choice("Recruitment", "criterion", self.criterion, CRITERIA)
        check_choice("Recruitment", "horizon", self.horizon, HORIZONS)
        check_choice("Recruitment", "trial_solver", self.trial_solver, TRIAL_SOLVERS)
        taus = self.activation_time_constants_s
        if not isinstance(taus, tuple | list) or len(taus) != 2:
            raise ValueError(f"Recruitment.activation_time_constants_s={taus!r} must be two "
                             "time constants (activation, deactivation) in s")
        for label, tau in zip(("activation", "deactivation"), taus, strict=True):
            check_number("Recruitment", f"activation_time_constants_s ({label})", tau, 0.0, 10.0,
                         "s")
        object.__setattr__(self, "activation_time_constants_s", tuple(float(t) for t in taus))
        if self.window_frames != 0:
            check_number("Recruitment", "window_frames", self.window_frames, 8, 1e6, "frames")
            if int(self.window_frames) != self.window_frames:
                raise ValueError(f"Recruitment.window_frames={self.window_frames!r} must be a "
                                 "whole number of frames (0: the whole trial)")
        if self.horizon == "trial" and self.criterion == "minmax":
            raise ValueError("Recruitment(horizon='trial') takes criterion 'quadratic' or "
                             "'polynomial', not 'minmax'")
        check_choice("Recruitment", "strength_model", self.strength_model, STRENGTH_MODELS)
        if self.criterion == "polynomial":
            check_number("Recruitment", "power", self.power, 1.01, 20.0, "")
        check_number("Recruitment", "reserve_weight", self.reserve_weight, 1.0, 1e12, "per Nm^2")
        check_number("Recruitment", "tolerance", self.tolerance, 1e-12, 1e-2, "")
        check_number("Recruitment", "max_iterations", self.max_iterations, 1, 10000, "")
        check_number("Recruitment", "minmax_epsilon", self.minmax_epsilon, 1e-9, 1.0, "")
        import qpsolvers

        if self.solver not in qpsolvers.available_solvers:
            raise ValueError(f"Recruitment.solver={self.solver!r} is not an installed solver; "
                             "installed: " + ", ".join(qpsolvers.available_solvers))
        for name, value in self.min_activation.items():
            check_number("Recruitment", f"min_activation[{name!r}]", value, 0.0, 1.0, "")

    def __hash__(self) -> int:
        return hash((self.criterion, self.power, self.solver, tuple(self.min_activation),
                     self.horizon, self.activation_time_constants_s, self.window_frames,
                     self.trial_solver))

    @property
    def strength(self) -> str:
        """Deprecated: ``strength_model`` (``Model.strength`` is the muscles' force in N)."""
        warnings.warn("Recruitment.strength is deprecated: use Recruitment.strength_model",
                      DeprecationWarning, stacklevel=2)
        return self.strength_model

    @property
    def p(self) -> float:
        """The criterion's power (2 for quadratic)."""
        return 2.0 if self.criterion == "quadratic" else float(self.power)


_generated_init = Recruitment.__init__


@functools.wraps(_generated_init)
def _init_with_deprecated_strength(self: Recruitment, *args: object, strength: str | None = None,
                                   **kwargs: object) -> None:
    """The dataclass's ``__init__``, also taking the former keyword ``strength=``."""
    if strength is not None:
        warnings.warn("Recruitment(strength=...) is deprecated: use strength_model= (a mode, "
                      "'simple' or 'hill'; Model.strength is the muscles' force in N)",
                      DeprecationWarning, stacklevel=2)
        if "strength_model" in kwargs:
            raise ValueError("Recruitment: give strength_model= only (strength= is its "
                             "deprecated name)")
        kwargs["strength_model"] = strength
    _generated_init(self, *args, **kwargs)


Recruitment.__init__ = _init_with_deprecated_strength  # type: ignore[method-assign]
