"""Events on a branch: a test function of the problem that changes sign between two points is
located by the secant-bisection (Illinois) method in the arclength along the predictor line, each
trial point corrected by the stepper (the test functions of AUTO and MatCont). Two families: the
spectrum's (`BranchProblem.tests`), located until the critical eigenvalue is within locate_tol of
its crossing, and a curve's normal-form coefficient (`BranchProblem.degeneracies`: a cusp, a
generalised period doubling, a Chenciner or Bautin point), located until the coefficient is
within DEGENERACY_TOL of its size at the step's ends (a coefficient by finite differences of the
flow carries errors of about 1e-5 of its size, so locate_tol's 1e-6 would not be reached), and
kept only where it is a zero at two difference steps (`confirmed`)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .problem import Event

DEGENERACY_TOL = 1e-4
NORMAL_FORM = ("coefficient", "coefficient_accuracy", "criticality")  # Event's fields from BranchProblem.normal_form
CONFIRM = 0.05  # a located zero is kept where the coefficient at h and 2h is below this share of its size at the ends
AGREE = 0.25  # ... and where at both ends the coefficients at h and 2h agree to this share


def spectral(pb, kind):
    """The measure of a spectrum's event: (the smooth test, the critical eigenvalue's distance from
    its crossing) at a corrected point."""

    def measure(z, spec):
        i, test = pb.critical(kind, spec)
        return test, pb.distance(kind, spec[i])

    return measure


def locate(stepper, za, va, ends, measure, tol):
    """The point between the accepted points where the event's test function crosses zero:
    secant-bisection (Illinois) in sigma, the arclength along va from za (trial points on the
    hyperplanes va.(z - za) = sigma, corrected), until measure's distance is within tol. `ends`:
    (sigma, z, spectrum, test, distance) of the two accepted points, whose hyperplanes they lie on
    (not corrected again). (z, spectrum, that distance). Where the corrector fails at a trial
    (near a branch point, where the augmented Jacobian is singular) the bracket is bisected
    instead, and if that fails too the best trial so far is the event: an event is never dropped
    once bracketed."""

    def g(sigma):
        out = stepper.correct(za + sigma * va, va)
        if out is None:
            return None
        z, _, spec, _, _ = out
        test, distance = measure(z, spec)
        return test, z, spec, distance

    (lo, *a), (hi, *b) = ends
    ga, gb = (a[2], a[0], a[1], a[3]), (b[2], b[0], b[1], b[3])
    if not ga[0] * gb[0] <= 0:
        return None  # no crossing of this test (e.g. a complex pair outside the circle turned real)
    best = min((ga, gb), key=lambda r: r[3])
    fa, fb = ga[0], gb[0]
    side = 0
    for _ in range(60):
        if best[3] <= tol or abs(hi - lo) < 1e-15 * max(1.0, abs(ends[1][0])):
            break
        mid = hi - fb * (hi - lo) / (fb - fa) if fb != fa and fa * fb < 0 else (lo + hi) / 2
        if not min(lo, hi) < mid < max(lo, hi):
            mid = (lo + hi) / 2
        gm = g(mid)
        if gm is None and mid != (lo + hi) / 2:  # a secant trial too near a branch point: bisect
            mid = (lo + hi) / 2
            gm = g(mid)
        if gm is None:  # the corrector fails inside the bracket: keep the best point, its accuracy says how good
            break
        if gm[3] < best[3]:
            best = gm
        if gm[0] * fb < 0:
            lo, fa = hi, fb
            side = 0
        else:
            fa = fa / 2 if side == 1 else fa
            side = 1
        hi, fb = mid, gm[0]
    return best[1], best[2], best[3]


def detect(stepper, branch, za, va, spec_a, spec_b, zb):
    """Every event between the accepted points za and zb (the step from za along va), located and
    appended to the branch; the stepper's watch told of each first (without its normal form,
    which it may take to compute elsewhere: PseudoArclength.watch)."""
    pb = stepper.pb
    n = len(za) - 1
    ta, tb = pb.tests(spec_a), pb.tests(spec_b)
    sigma_b = float(va @ (zb - za))  # zb's hyperplane along va (the predictor's, to O(ds^3))
    found = []
    for kind in ta:
        a, b = ta[kind], tb[kind]
        if (a != b) if isinstance(a, int) else (a * b < 0):
            measure = spectral(pb, kind)
            found.append((kind, measure, measure(za, spec_a), measure(zb, spec_b), stepper.s["locate_tol"], False))
    da, db = pb.degeneracies(za[:n], za[n]), pb.degeneracies(zb[:n], zb[n])
    for kind in da:
        if da[kind][0] * db[kind][0] < 0:
            scale = max(abs(da[kind][0]), abs(db[kind][0]))

            def measure(z, spec, kind=kind, scale=scale):
                c = pb.degeneracies(z[:n], z[n])[kind][0]
                return c, abs(c) / scale if c == c else math.inf

            at = [(d[kind][0], abs(d[kind][0]) / scale) for d in (da, db)]
            found.append((kind, measure, *at, DEGENERACY_TOL, True))
    for kind, measure, at_a, at_b, tol, degeneracy in found:
        ends = ((0.0, za, spec_a, *at_a), (sigma_b, zb, spec_b, *at_b))
        located = locate(stepper, za, va, ends, measure, tol)
        if located is None:
            continue
        z, spec, accuracy = located
        x, p = z[:n], z[n]
        if degeneracy and not confirmed(pb, kind, za, zb, z):
            continue  # a sign change through a pole or the differences' noise, not a zero
        i, _ = pb.critical(kind, spec)
        w, V = np.linalg.eig(pb.matrix(x, p))
        j = int(np.argmin(np.abs(w - spec[i])))
        vec = V[:, j]
        vec = (vec / np.linalg.norm(vec)).real if abs(spec[i].imag) < 1e-12 else vec / np.linalg.norm(vec)
        name = pb.classify(kind, x, p, branch.symmetric[-1])
        event = Event(name, float(p), x.copy(), spec, vec, accuracy, len(branch.values) - 1)
        forms = lambda name=name, x=x, p=p: pb.normal_form(name, x, p)  # noqa: E731
        # a branch born there may start now, before the normal form, which the watch may take too
        later = stepper.watch is not None and stepper.watch.located(branch, len(branch.events), event, forms)
        branch.events.append(event if later else with_normal_form(event, forms()))


def with_normal_form(event: Event, form: tuple) -> Event:
    """The event with its (coefficient, accuracy, criticality) from BranchProblem.normal_form."""
    return dataclasses.replace(event, **dict(zip(NORMAL_FORM, form)))


def confirmed(pb, kind, za, zb, z) -> bool:
    """Whether the coefficient's zero located at z between the accepted points za and zb is one at
    both difference steps h and 2h: at each end the two agree within AGREE (the differences have
    converged there) and change sign between the ends, and at z both are within CONFIRM of the
    coefficient's size at the ends. Near a fold-flip point a period doubling's c passes through a
    pole, and on a strongly nonlinear orbit the differences' errors flip its sign: neither is a
    zero."""
    n = len(z) - 1
    a, b, m = (pb.degeneracies(v[:n], v[n], (1, 2))[kind] for v in (za, zb, z))
    if not np.all(np.isfinite([*a, *b, *m])):
        return False
    if a[0] * b[0] >= 0 or max(abs(a[1] - a[0]) / abs(a[0]), abs(b[1] - b[0]) / abs(b[0])) > AGREE:
        return False  # no change of sign, or the steps disagree at an end (not converged in h there)
    return bool(max(map(abs, m)) <= CONFIRM * max(abs(a[0]), abs(b[0])))
