"""The contract of a continuation problem (`BranchProblem`) and what continuation produces: a
`Branch` of solutions with its `Event`s (bifurcations), for any stepper (runtime/continuation/).

A problem is a family of solutions x of G(x; p) = 0 in one parameter p (periodic orbits:
orbits.py; fixed points of an autonomous system: fixed_points.py; a bifurcation curve in two
parameters, an augmented system: curve.py): its residual and Jacobian, the spectrum that decides
stability, the test functions whose sign change marks a bifurcation, the critical eigenvalue of
each, how an event is named, and what a point is (amplitude, harmonics, symmetry).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from ..model import Model

EVENTS = ("fold", "period_doubling", "neimark_sacker", "pitchfork", "hopf")


class BranchProblem(Protocol):
    """What a stepper needs of a problem (orbits.py and fixed_points.py implement it)."""

    kind: str  # "orbit", "fixed_point"
    model: Model
    name: str  # the parameter continued
    fixed: dict  # the other parameters' values
    k: int  # the period multiple of an orbit (0: a fixed point)

    def residual(self, x, p) -> tuple | None:
        """(G, G_x, spectrum) at (x, p), or None where it cannot be computed (a failed flow)."""

    def g_only(self, x, p) -> np.ndarray | None:
        """G alone (for the parameter derivative by a difference), or None."""

    def tol(self, x) -> float:
        """Newton's tolerance on max|G| at x."""

    def describe(self, x, p) -> dict:
        """The point's amplitude, harmonics and symmetry (None where none is analysed)."""

    def is_stable(self, spectrum) -> bool: ...

    def tests(self, spectrum) -> dict:
        """Test functions by event kind: a float whose sign changes, or an int count that changes."""

    def degeneracies(self, x, p, steps=(1,)) -> dict:
        """Test functions by codimension-2 kind that need more than the spectrum, each a tuple of
        its values at the given multiples of its difference step: a curve's normal-form
        coefficient, whose zero is a cusp, generalised period doubling, Chenciner or Bautin point
        (curve.py); {} for a problem without them."""

    def critical(self, kind: str, spectrum) -> tuple[int, float]:
        """(index of the critical eigenvalue, a smooth test that changes sign at the crossing)."""

    def distance(self, kind: str, eigenvalue) -> float:
        """How far the critical eigenvalue is from its crossing (a located event's accuracy)."""

    def classify(self, kind: str, x, p, was_symmetric) -> str:
        """The event's name (a fold on a symmetric orbit may be a pitchfork)."""

    def matrix(self, x, p) -> np.ndarray:
        """The linearisation whose eigenvector at an event is the critical direction."""

    def accept(self, x, p) -> None:
        """A point was accepted (an augmented problem renews its borders there; a period-k orbit's
        keeps its segments to predict the next point's)."""

    def normal_form(self, kind: str, x, p) -> tuple[float, float, str]:
        """(the event's normal-form coefficient, its accuracy, its criticality); (nan, nan, "")
        where the problem computes none."""


@dataclass(frozen=True)
class Known:
    """A solution a stepper starts from: `state` at parameter value `value`; `symmetric` where the
    problem analyses symmetry (None: not analysed); `direction`, the branch's tangent in (x, p)
    where it is known (a branch born at a bifurcation leaves it along its critical eigenvector)."""

    state: np.ndarray
    value: float
    symmetric: bool | None = None
    direction: np.ndarray | None = None


class Stepper(Protocol):
    """A continuation algorithm over one BranchProblem (the registry STEPPERS, in the package).

    `run(start, values)` continues the problem's branch from the known solutions `start` (nearest
    first; a stepper uses as many as its predictor needs) towards the parameter values `values`,
    and returns the Branch it reached; Branch.status says why it stopped ("ok": it reached them).
    What `values` means is the stepper's: the points of a natural-parameter line, or the end of the
    range an arclength stepper walks with steps of its own."""

    name: str

    def __init__(self, problem: BranchProblem, settings: dict) -> None: ...

    def run(self, start: Sequence[Known], values: Sequence[float]) -> Branch: ...


@dataclass(frozen=True)
class Event:
    """A bifurcation located on a branch: `kind` in EVENTS, at parameter value `value`, with the
    state, spectrum and critical eigenvector there (`vector`, for switching branches), the
    test function's magnitude where it was located (`accuracy`), and its normal-form coefficient
    and criticality where the problem computes them."""

    kind: str
    value: float
    state: np.ndarray
    spectrum: np.ndarray
    vector: np.ndarray
    accuracy: float
    index: int  # the branch point after which it lies
    coefficient: float = math.nan  # the normal form's (normal_form.py)
    coefficient_accuracy: float = math.nan
    criticality: str = ""  # supercritical, subcritical, nondegenerate (a fold); "" where not computed

    def to_dict(self) -> dict:
        return {
            "kind": self.kind,
            "value": self.value,
            "state": self.state.tolist(),
            "spectrum": [[float(z.real), float(z.imag)] for z in self.spectrum],
            "accuracy": self.accuracy,
            "after_point": self.index,
            "coefficient": self.coefficient,
            "coefficient_accuracy": self.coefficient_accuracy,
            "criticality": self.criticality,
        }


@dataclass
class Branch:
    """A continued branch: per point the parameter, state, spectrum, stability and amplitudes."""

    system: str
    parameter: str
    kind: str  # "orbit" or "fixed_point"
    state_labels: tuple
    fixed: dict
    period_multiple: int = 0
    values: list = field(default_factory=list)
    states: list = field(default_factory=list)
    spectra: list = field(default_factory=list)
    stable: list = field(default_factory=list)
    symmetric: list = field(default_factory=list)
    amplitude: list = field(default_factory=list)  # max |x_i| over the orbit (|x_i| for a fixed point)
    harmonics: list = field(default_factory=list)  # (n, H): amplitude at j x the forcing frequency, j = 1..H
    residuals: list = field(default_factory=list)  # max|G| where the corrector stopped
    iterations: list = field(default_factory=list)  # the corrector's Newton iterations
    events: list = field(default_factory=list)
    status: str = "ok"
    message: str = ""
    model: Model | None = field(default=None, repr=False, compare=False)  # for to_xarray's names and units

    @classmethod
    def of(cls, problem: BranchProblem) -> Branch:
        """An empty branch of `problem` (its system, parameter, kind, fixed values, period multiple)."""
        model = problem.model
        return cls(
            model.name,
            problem.name,
            problem.kind,
            tuple(model.state_labels),
            dict(problem.fixed),
            problem.k,
            model=model,
        )

    def to_xarray(self):
        """This branch alone as a continuation file's Dataset (`Branches.to_xarray`: all of them)."""
        from ..branches import to_dataset

        return to_dataset([self], self.model, {})

    def add(self, value, state, spectrum, stable, symmetric, amplitude, harmonics, residual, iterations):
        """One point more, every per-point list in step."""
        self.values.append(float(value))
        self.states.append(state)
        self.spectra.append(spectrum)
        self.stable.append(bool(stable))
        self.symmetric.append(symmetric)
        self.amplitude.append(amplitude)
        self.harmonics.append(harmonics)
        self.residuals.append(float(residual))
        self.iterations.append(int(iterations))

    @property
    def first_harmonic(self) -> list:
        """Each point's amplitudes at the forcing frequency (NaN for fixed points)."""
        return [h[:, 0] if h.shape[1] else np.full(h.shape[0], np.nan) for h in self.harmonics]


def is_complex(z) -> np.ndarray:
    """Which of the eigenvalues z are complex (not real to rounding)."""
    return np.abs(z.imag) > 1e-9 * np.maximum(1, np.abs(z))


# A complex pair of multipliers counts as outside the unit circle past 1 + NEUTRAL_BAND: a
# conservative system's pair sits on the circle, and its computed moduli scatter about 1 by the
# flow's error (Mathieu's zero solution at the shooting's rtol 1e-10: from -4e-11 to +2e-11 with
# a), which a count at 1 itself read as Neimark-Sacker points (at q = 0.5: one in the first
# stability zone, where by the step; tests/test_curves.py). A crossing is then located where
# |mu| = 1 + NEUTRAL_BAND, a bias of 1e-9 in the modulus.
NEUTRAL_BAND = 1e-9


def pairs_outside(mu) -> int:
    """How many of the multipliers mu are complex and outside the unit circle (past NEUTRAL_BAND):
    the test function of a complex pair's crossing."""
    return int(np.sum(is_complex(mu) & (np.abs(mu) > 1 + NEUTRAL_BAND)))


def nearest_pair(mu) -> tuple[int, float]:
    """(index, |mu| - 1 - NEUTRAL_BAND) of the complex multiplier nearest the unit circle, the
    smooth test that locates pairs_outside's change (NaN where none is complex)."""
    d = np.where(is_complex(mu), np.abs(np.abs(mu) - 1), np.inf)
    i = int(np.argmin(d))
    return i, (float(abs(mu[i]) - 1 - NEUTRAL_BAND) if np.isfinite(d[i]) else math.nan)
