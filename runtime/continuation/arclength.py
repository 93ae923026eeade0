"""The pseudo-arclength stepper (Keller 1977; Kuznetsov, Elements of Applied Bifurcation Theory,
ch. 10): a step is the tangent v of the branch (the null vector of [G_x | G_p], oriented as the
last one), a predictor z + ds v (+ ds^2/2 kappa, the branch's curvature from the last step's turn
of the tangent), and Newton on (G(z) = 0, v.(z - z_pred) = 0); ds halves when Newton fails or the
corrected point looks like another branch's, and grows by 1.5 after an easy step, within
[ds_min, ds_max]. Events between two points are located by events.py with this corrector."""

from __future__ import annotations

import contextlib
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from ..model import ParameterError
from ..settings import Settings, setting
from .events import detect
from .problem import Branch, BranchProblem, Known

# a switched branch may go this share of its range below the range's lower end (past its birth where
# it is continued upwards: a subcritical branch leaves backwards before it folds over)
SWITCHED_SLACK = 0.05
# a corrected point is another branch's (the step is halved) where the corrector moved it farther
# than JUMP_SHARE of the step from the predictor, or the tangent turned by more than MAX_TURN
# radians in one step: on the PD robot's period-16 branch, a step of ds_max landed 4 ds from its
# predictor with the tangent turned 40 degrees, on a stable orbit at Kv 2.49 (the branch's own
# neighbours turn by 13 degrees at most and move 0.03 ds)
JUMP_SHARE = 0.5
MAX_TURN = math.radians(30)
# the corrector accepts a point whose last Newton step was below the tolerance where max|G| is
# within this many tolerances (the flow's noise in G, multiplied by the orbit's multipliers)
NOISE_SHARE = 100.0


# unstable points in a row (past its own next bifurcation it is of little use and, with
# multipliers in the hundreds and k periods per flow, costs the most). The first branch runs on
# (its unstable parts, the middle of a fold's S, are part of the picture).
@dataclass(frozen=True)
class ContinuationSettings(Settings):
    """The pseudo-arclength stepper's settings (`continue`, `robochaos.continuation`)."""

    kind: ClassVar[str] = "continuation setting"
    ds: float = setting(0.01, "first arclength step (by default within a given ds_min and ds_max)", gt=0)
    ds_min: float = setting(1e-6, "smallest arclength step (the branch stops below it)", gt=0)
    ds_max: float = setting(0.05, "largest arclength step", gt=0)
    max_points: int = setting(400, "points per branch at most", ge=2)
    max_unstable: int = setting(25, "a switched branch stops after this many unstable points in a row", ge=2)
    corrector_iter: int = setting(8, "Newton iterations of the corrector at most", ge=2)
    locate_tol: float = setting(1e-6, "an event is located until its test function is below it", gt=0)
    fd_step: float = setting(1e-7, "finite-difference step of the parameter derivative", gt=0)
    predictor: str = setting(
        "curvature",
        "curvature: z + ds v + ds^2/2 kappa, kappa the tangent's turn over the last step per unit arclength "
        "(third-order accurate: fewer Newton iterations); tangent: z + ds v (Keller's)",
        choices=("curvature", "tangent"),
    )
    corrector: str = setting(
        "compiled",
        "compiled: Newton's iterations in the engine, without the GIL, where the problem has them (periodic "
        "orbits of an unsampled forced system, with parameter_derivative flow; period-k ones by multiple "
        "shooting from k = 2); python: single shooting's iterations in Python over the flows",
        choices=("compiled", "python"),
    )
    parameter_derivative: str = setting(
        "flow",
        "flow: G_p integrated with the variational equations in the same flow as G and G_x (df/dp by "
        "fd_step), where the problem can; difference: a forward difference of G by a second, plain flow",
        choices=("flow", "difference"),
    )
    normal_forms: int = setting(
        1,
        "1: a bifurcation curve's normal-form coefficient at every point, for its cusp, generalised period "
        "doubling, Chenciner and Bautin points (on a robot's orbits about half of the curve's cost); 0: not",
        choices=(0, 1),
    )

    def check(self):
        if not self.ds_min <= self.ds <= self.ds_max:
            raise ParameterError(f"need ds_min <= ds <= ds_max, got {self.ds_min}, {self.ds}, {self.ds_max}")


CONTINUATION_DEFAULTS = ContinuationSettings.defaults()


def _check(s: dict) -> dict:
    """The checked settings; ds, where not given, no larger than a given ds_max or smaller than a given ds_min."""
    if "ds" not in s:
        lo, hi = s.get("ds_min", CONTINUATION_DEFAULTS["ds_min"]), s.get("ds_max", CONTINUATION_DEFAULTS["ds_max"])
        if isinstance(lo, (int, float)) and isinstance(hi, (int, float)):
            s = {**s, "ds": min(max(CONTINUATION_DEFAULTS["ds"], lo), hi)}
    return ContinuationSettings.of(s).as_dict()


class PseudoArclength:
    """The pseudo-arclength stepper over one BranchProblem (STEPPERS["arclength"])."""

    name = "arclength"

    def __init__(self, problem: BranchProblem, settings: dict) -> None:
        self.pb, self.s = problem, _check(settings)
        # continue_orbits on threads (pool.py Watch): watch.located(branch, index, event, forms) as
        # each event is found, before its normal form (events.detect: a branch born there may start
        # at once, and forms() may be computed elsewhere: True), watch.turn() around each correction
        self.watch = None
        # G_p from the flow of G and G_x: OrbitProblem's `augmented` and `arclength_correct` (not
        # part of BranchProblem), not for a sampled system (its `parameter_flow` False)
        self.flow_p = self.s["parameter_derivative"] == "flow" and getattr(problem, "parameter_flow", False)

    def jacobian(self, x, p):
        """(G, [G_x | G_p], spectrum): G_p from the same flow as G (`parameter_derivative` "flow",
        where the problem has `augmented`), else by a forward difference of G with a second, plain
        flow, whose G differs from the variational flow's by their integration errors (on a strongly
        unstable orbit enough to spoil G_p: more Newton iterations); None where the flow fails or p
        leaves the parameter's allowed range (the step is then shortened)."""
        h = self.s["fd_step"] * max(1.0, abs(p))
        try:
            if self.flow_p:
                return self.pb.augmented(x, p, h)  # type: ignore[attr-defined]
            r = self.pb.residual(x, p)
            if r is None:
                return None
            G, Gx, spec = r
            Gh = self.pb.g_only(x, p + h)
        except ParameterError:
            return None
        if Gh is None:
            return None
        return G, np.column_stack([Gx, (Gh - G) / h]), spec

    @staticmethod
    def tangent(A, previous):
        """The unit null vector of A (n x (n+1)), oriented along `previous`."""
        v = np.linalg.svd(A)[2][-1]
        return -v if v @ previous < 0 else v

    def correct(self, z_pred, v):
        """Newton on (G, v.(z - z_pred)) from z_pred: (z, A, spectrum, iterations, G) or None. It
        has converged where max|G| is within the problem's tolerance, or where the last Newton step
        moved z by less than the tolerance and max|G| is within NOISE_SHARE of it (G's own noise:
        a period-16 orbit with multipliers of 5000 computes G to about 1e-8, the tolerance, and
        Newton would bounce there until it gave up). None at once where the residual grows after
        the first iteration (Newton diverging: the step is then halved without spending
        corrector_iter flows on it). Where the problem has it (`corrector` "compiled"), the same
        iterations run in the engine without the GIL (OrbitProblem.arclength_correct)."""
        with self.watch.turn() if self.watch is not None else contextlib.nullcontext():
            return self._correct(z_pred, v)

    def _correct(self, z_pred, v):
        if self.flow_p and self.s["corrector"] == "compiled":
            return self.pb.arclength_correct(  # type: ignore[attr-defined]
                z_pred, v, self.s["corrector_iter"], self.s["fd_step"], NOISE_SHARE
            )
        z = z_pred.copy()
        n = len(z) - 1
        last = step = math.inf
        for it in range(self.s["corrector_iter"] + 1):
            r = self.jacobian(z[:n], z[n])
            if r is None:
                return None
            G, A, spec = r
            size, tol = float(np.max(np.abs(G))), self.pb.tol(z[:n])
            if size <= tol or (step <= tol and size <= NOISE_SHARE * tol):
                return z, A, spec, it, G
            if it == self.s["corrector_iter"] or (it >= 2 and size > last):
                return None
            last = size
            try:
                dz = np.linalg.solve(np.vstack([A, v]), -np.append(G, v @ (z - z_pred)))
            except np.linalg.LinAlgError:
                return None
            z, step = z + dz, float(np.max(np.abs(dz)))
            if not np.all(np.isfinite(z)):
                return None
        return None

    def run(self, start: Sequence[Known], values: Sequence[float]) -> Branch:
        """The branch from start[0] through the range from its value to values[-1]. A start with a
        direction is a branch born at a bifurcation (switching.py): it leaves along that direction,
        may go SWITCHED_SLACK of the range below the range, and stops after max_unstable unstable
        points in a row; any other leaves with dp/ds of the sign of the range."""
        first, end = start[0], float(values[-1])
        branch = Branch.of(self.pb)
        z0 = np.append(np.asarray(first.state, dtype=float), float(first.value))
        lo, hi = sorted((float(first.value), end))
        switched = first.direction is not None
        if switched:
            span = max(hi - lo, 1e-12)
            below, above = SWITCHED_SLACK * span, 1e-9 * span
        else:
            below = above = 1e-9 * max(1.0, hi - lo)
        stop = lambda z: not (lo - below <= z[-1] <= hi + above)  # noqa: E731
        return self.walk(branch, z0, end - first.value, stop, first.direction, switched)

    def walk(self, branch: Branch, z0, direction: float, stop, v0=None, switched: bool = False, land=None) -> Branch:
        """Continue from z0 = (x, p), leaving with dp/ds of the sign of `direction` (or along v0),
        until stop(z) is true at a point (then status "ok"), max_points, or the step fails. Where
        `land(z, z1)` gives (a predicted point, the unit vector of the coordinate it fixes), the last
        point is corrected onto that coordinate's bound instead (a curve ends on its span's edge)."""
        n = len(z0) - 1
        r = self.jacobian(z0[:n], z0[n])
        if r is None:
            branch.status, branch.message = "failed", "the flow failed at the first point"
            return branch
        G, A, spec = r
        guide = v0 if v0 is not None else np.append(np.zeros(n), math.copysign(1.0, direction))
        v = self.tangent(A, guide)
        z = z0
        self._record(branch, z, spec, G, 0)
        ds = self.s["ds"]
        unstable = 0
        kappa = np.zeros_like(z0)  # the branch's curvature vector (d v / d s), from the last step
        # tangents compared from the second point on (a switched branch's start is a bifurcation
        # point, where the null space of [G_x | G_p] is two-dimensional and its tangent no guide),
        # and only where the points lie on one curve (not a cycle's moving section)
        compared = lambda: len(branch.values) > 1 and getattr(self.pb, "one_curve", True)  # noqa: E731
        while len(branch.values) < self.s["max_points"]:
            predicted = predict(z, v, kappa if self.s["predictor"] == "curvature" else None, ds)
            out = self.correct(predicted, v)
            v1 = None if out is None else self.tangent(out[1], v)
            if v1 is not None and compared() and jumped(out[0], v1, predicted, v, ds):
                out = None
            if out is None:
                ds /= 2
                if ds < self.s["ds_min"]:
                    branch.status = "step_too_small"
                    branch.message = (
                        f"the corrector failed (or landed on another branch) at every step down to ds_min = "
                        f"{self.s['ds_min']:g} after {self.pb.name} = {z[n]:.6g}"
                    )
                    break
                continue
            z1, A1, spec1, iters, G1 = out
            done = stop(z1)
            if done and land is not None:
                target = land(z, z1)
                landed = None if target is None else self.correct(*target)
                if landed is not None:
                    z1, A1, spec1, iters, G1 = landed
                    v1 = self.tangent(A1, v)
            detect(self, branch, z, v, spec, spec1, z1)
            if compared():
                kappa = (v1 - v) / max(float(np.linalg.norm(z1 - z)), 1e-300)
            z, v, spec = z1, v1, spec1
            self._record(branch, z, spec, G1, iters)
            if done:
                break
            unstable = 0 if branch.stable[-1] else unstable + 1
            if switched and unstable >= self.s["max_unstable"]:
                branch.status = "unstable"
                branch.message = f"stopped after {unstable} unstable points in a row (max_unstable)"
                break
            if iters <= 3:
                ds = min(ds * 1.5, self.s["ds_max"])
        else:
            branch.status, branch.message = "max_points", f"stopped after max_points = {self.s['max_points']}"
        if branch.status == "ok":
            branch.message = f"reached {self.pb.name} = {z[n]:.6g}"
        return branch

    def _record(self, branch, z, spec, G, iterations: int):
        n = len(z) - 1
        self.pb.accept(z[:n], z[n])
        info = self.pb.describe(z[:n], z[n])
        branch.add(
            z[n],
            z[:n].copy(),
            spec,
            self.pb.is_stable(spec),
            info["symmetric"],
            info["amplitude"],
            info["harmonics"],
            np.max(np.abs(G)),
            iterations,
        )


def predict(z, v, kappa, ds: float):
    """The predictor ds along the branch from z: z + ds v, + ds^2/2 kappa where the curvature vector
    kappa is given (None: the tangent's line)."""
    return z + ds * v if kappa is None else z + ds * v + 0.5 * ds * ds * kappa


def jumped(z1, v1, predicted, v, ds: float) -> bool:
    """Whether the corrected point z1 (tangent v1) of a step of length ds from `predicted` (tangent v)
    looks like another branch's: corrected farther than JUMP_SHARE ds, or the tangent turned by
    more than MAX_TURN."""
    return bool(np.linalg.norm(z1 - predicted) > JUMP_SHARE * ds or v1 @ v < math.cos(MAX_TURN))
