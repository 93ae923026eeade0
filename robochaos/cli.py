"""The `robochaos` command line, a thin layer over the Python API (robochaos/api.py).

One error path: an expected failure (bad input, an output that cannot be written, a scheduler
that cannot be reached, a failed build: `RobochaosError`) exits with status 2 and a message naming
the thing and what is allowed; an I/O error exits 1 with the file named; anything else is a bug,
printed with its traceback and a request to report it (status 70). `--json` output is strict
JSON (null for a non-finite number), and nothing else goes to standard output while it is made.
sympy is imported only for `--system` (to derive a user's file), never for the built-in models.
"""

from __future__ import annotations

import argparse
import inspect
import json
import math
import re
import signal
import statistics
import sys
import traceback
from pathlib import Path

from .api import RobochaosError, __version__

BUG = 70  # EX_SOFTWARE: an unexpected error, reported with its traceback


class UsageError(RobochaosError):
    """Options that do not go together, or a value the parser refused; `prog` names the command."""

    def __init__(self, message: str, prog: str = "robochaos"):
        super().__init__(message)
        self.prog = prog


class Parser(argparse.ArgumentParser):
    """argparse whose refusals are UsageErrors, printed as one line like every other error."""

    def error(self, message):
        raise UsageError(f"{message} (`{self.prog} --help` lists the options)", self.prog)


class Terminated(KeyboardInterrupt):
    """SIGTERM: stop as Ctrl-C does (a map keeps its finished points)."""


def _terminated(signum, frame):
    raise Terminated()


def _finite(value):
    """`value` with every non-finite float replaced by None, for strict JSON."""
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def print_json(obj, indent=2):
    """Strict JSON on standard output: NaN and infinities become null (RFC 8259 has neither)."""
    print(json.dumps(_finite(obj), indent=indent, allow_nan=False))


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, got {text!r}")
    return value


def _assignment(text: str) -> tuple[str, float]:
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"must look like NAME=VALUE, got {text!r}")
    return name.strip(), _number(value)


def _range_assignment(text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"must look like NAME=VALUE or NAME=FROM:TO, got {text!r}")
    return name.strip(), value.strip()


SPELLINGS = (("omega", "Omega"), ("e", "e"), ("kp", "Kp"), ("kv", "Kv"))  # the robots' options, map axis order
PAPER_GRID = (("Kp", "0:100:51"), ("Kv", "0:20:21"))  # the paper's maps (Fig. 2, 4), a built-in robot's default


def _add_system_options(p: argparse.ArgumentParser, slow=False, axes=False, ranges=""):
    """--controller/--system, the robots' parameter spellings and --param; on `map` the spellings are
    axes; where `ranges` names a range's form (FROM:TO on `continue`, FROM:TO:COUNT on `diagram` and
    `attractors`), one of them (or one --param) may be given as that range: the one parameter
    continued or swept."""
    from . import api

    g = p.add_argument_group("system and parameters")
    g.add_argument(
        "--controller",
        choices=api.builtin_systems(),
        default=None,
        help="a built-in system (generated/index.json): pd (eq. 8-9) or model (computed torque, eq. 11); default pd",
    )
    g.add_argument(
        "--system",
        type=Path,
        help="your own system file, a Python file that is run to define `system = System(...)`"
        + (" and `problem = MMSProblem(...)` (its slow flow)" if slow or axes else "")
        + " (docs/systems.md); only run files you trust",
    )
    form = (
        "a value, a list a,b,c or a range start:stop:count (an axis of the map)"
        if axes
        else f"a value, or {ranges} for the one parameter {'continued' if ranges == 'FROM:TO' else 'swept'}"
        if ranges
        else "a value"
    )
    kind = str if axes or ranges else _number
    g.add_argument("--Kp", "--kp", dest="kp", type=kind, help=f"proportional gain Kp: {form}")
    g.add_argument("--Kv", "--kv", dest="kv", type=kind, help=f"derivative gain Kv: {form}")
    g.add_argument(
        "--omega", "--Omega", dest="omega", type=kind, help=f"frequency of the desired trajectory Omega, rad/s: {form}"
    )
    g.add_argument("--e", dest="e", type=kind, help=f"model mismatch e > -1, model-based control only: {form}")
    g.add_argument(
        "--param",
        type=_range_assignment if ranges else _assignment,
        action="append",
        default=[],
        metavar="NAME=VALUE" + (f"|NAME={ranges}" if ranges else ""),
        help="any parameter of the system, fixed, repeatable (e.g. --param m2=9)"
        + (
            f"; NAME={ranges} is the parameter {'continued' if ranges == 'FROM:TO' else 'swept'} "
            f"(e.g. --param Kv={'4:0.5' if ranges == 'FROM:TO' else '4:0.5:120'})"
            if ranges
            else ""
        ),
    )
    if axes:
        g.add_argument(
            "--axis",
            action="append",
            default=[],
            metavar="NAME=VALUES",
            help="an axis over any parameter, repeatable, 1 to 4 in all, outermost first: NAME=start:stop:count "
            "or NAME=a,b,c (e.g. --axis rho=20:30:11); negative values work (--axis e=-0.9:-0.1:9); "
            "the spellings above come first, in the order Omega, e, Kp, Kv; without any axis a "
            "built-in robot gets the paper's grid Kp=0:100:51, Kv=0:20:21",
        )


def _system(args):
    """The system the options name: a file (--system) or a built-in (--controller, default pd)."""
    if args.system and args.controller:
        raise UsageError("give either --controller or --system, not both")
    if args.system and getattr(args, "variant", None) is not None:
        raise UsageError("--variant is for the built-in systems; a system file has one slow flow (its `problem`)")
    return args.system or args.controller or "pd"


def _model(args):
    from . import api

    return api.load(_system(args))


def _once(pairs) -> dict:
    """{name: value} from (name, value, how it was given) triples; a UsageError naming both
    spellings where a name comes twice (no silent choice between them)."""
    values: dict = {}
    given: dict = {}
    for name, value, how in pairs:
        if name in values:
            raise UsageError(f"`{name}` given twice, as {given[name]} and as {how}: give it once")
        values[name], given[name] = value, how
    return values


def _spelled(args) -> list[tuple]:
    """The robots' spellings given (--Kp, --Kv, --omega, --e) as (name, value, how) triples."""
    return [(name, v, f"--{flag} {_show(v)}") for flag, name in SPELLINGS if (v := getattr(args, flag)) is not None]


def _given_params(args) -> list[tuple]:
    """Each --param as a (name, value, how) triple."""
    return [(n, v, f"--param {n}={_show(v)}") for n, v in args.param]


def _params(args) -> dict:
    return _once(_given_params(args) + _spelled(args))


def cmd_lyap(args) -> int:
    from . import api

    model = _model(args)
    settings = _given(args, args.settings)
    res = api.lyapunov(model, _params(args), args.start, exponents=args.exponents, **settings)
    if args.json:
        print_json(res.to_dict())
    else:
        print(format_result(res, model.manifest["time"]))
    return 0 if res.status == "ok" else 1


def _numbers(values) -> str:
    return "(" + ", ".join(f"{v:.6g}" for v in values) + ")"


def format_result(res, time_name: str) -> str:
    lines = [f"system {res.system}: status {res.status} ({res.message})"]
    if res.status == "ok":
        lines.append(
            f"Lyapunov exponents over {time_name} in ({res.settings['transient']:g}, "
            f"{res.settings['t_end']:g}], {res.settings['blocks']} blocks:"
        )
        lines.append(f"  {'k':>2} {'per unit ' + time_name:>16} {'stderr':>10} {'per second':>12}")
        for k, (lam, err, lam_s) in enumerate(zip(res.exponents, res.stderr, res.exponents_per_second), 1):
            lines.append(f"  {k:>2} {lam:>16.5f} {err:>10.5f} {lam_s:>12.5f}")
        lines.append(
            f"largest exponent, first block {res.largest_first_block:.5f}, "
            f"last block {res.largest_last_block:.5f}, positive in {res.positive_block_fraction:.0%} "
            "of the blocks"
        )
        rule = res.sum_rule
        if rule:
            lines.append(
                f"sum of exponents {rule['sum']:.5f}; mean divergence {rule['divergence']:.5f} (sum rule "
                f"{'holds' if rule['ok'] else 'FAILS'}: difference {rule['difference']:.2g}, tolerance "
                f"{rule['tolerance']:.2g})"
            )
        if res.tracking_error:
            errs = ", ".join(f"{k} {v:.4g}" for k, v in res.tracking_error.items())
            lines.append(f"largest tracking error after the transient (rad): {errs}")
        if res.equilibrium is not None:
            eig = ", ".join(
                f"{v.real:.6g}{v.imag:+.6g}j" if v.imag else f"{v.real:.6g}" for v in res.equilibrium["eigenvalues"]
            )
            lines.append(f"the run ends at the equilibrium {_numbers(res.equilibrium['state'])}, eigenvalues {eig}")
        if res.end_orbit is not None:
            o = res.end_orbit
            lines.append(
                f"the run ends on a stable period-{o['period_multiple']} orbit through {_numbers(o['state'])} "
                f"at {time_name} = {o['time']:g}, multiplier moduli {_numbers(o['moduli'])}"
            )
        if res.coexisting is not None:
            o = res.coexisting
            lines.append(
                f"a stable period-{o['period_multiple']} orbit beside the run (from seed {o['seed']}) through "
                f"{_numbers(o['state'])} at {time_name} = {o['time']:g}, multiplier moduli {_numbers(o['moduli'])}"
            )
        lines.append(f"verdict: {res.verdict} ({res.verdict_reason})")
    lines += [f"warning: {w}" for w in res.warnings]
    return "\n".join(lines)


def _slow_model(args):
    from . import api

    return api.load_slow_flow(_system(args), args.variant)


def cmd_coefficients(args) -> int:
    """Every named quantity of the slow flow (omega, c2k, F, E_f, sigma, theta, J...) at one parameter set."""
    from . import api

    model = _slow_model(args)
    values = api.coefficients(model, _params(args))
    if args.json:
        print_json({"system": model.name, "values": values})
    else:
        print(f"slow flow {model.name} ({model.manifest['description']})")
        for name, value in values.items():
            print(f"  {name:>22} = {value: .10g}")
    return 0


PLOT_SAMPLES = 2001  # points per curve in `slowflow --plot`


def _check_plot(path: Path | None, flag: str = "--plot"):
    """A --plot path whose folder exists and whose suffix names a format matplotlib writes, before any work."""
    if path is None:
        return
    from . import api

    try:
        api.image_file(path)
    except RobochaosError as exc:  # an OutputError
        raise UsageError(f"{flag} {exc}") from None


def cmd_slowflow(args) -> int:
    """Integrate the slow flow from a start and print (or plot) the trajectory, saying where the
    printed rows are too far apart for the oscillation they sample."""
    import numpy as np

    from . import api

    _check_plot(args.plot)
    model = _slow_model(args)
    if not (args.t_end > 0 and args.samples >= 2):
        raise UsageError(f"--t-end must be positive and --samples at least 2, got {args.t_end}, {args.samples}")
    times = np.linspace(0.0, args.t_end, args.samples)
    settings = _given(args, args.settings)
    traj = api.trajectory(model, times, _params(args), args.start, **settings)
    dense = api.trajectory(
        model, np.linspace(0.0, args.t_end, max(args.samples, PLOT_SAMPLES)), _params(args), args.start, **settings
    )
    if args.json:
        print_json(traj.to_dict(), indent=1)
    else:
        print(f"slow flow {model.name}: status {traj.status} ({traj.message})")
        print("  " + " ".join(f"{h:>12}" for h in [model.manifest["time"], *model.state_labels]))
        for t, row in zip(times, traj.y):
            print("  " + " ".join(f"{v:>12.6g}" for v in (t, *row)))
        period = shortest_swing(dense.t, dense.y)
        if period < 2 * (times[1] - times[0]):
            print(
                f"  (the flow oscillates with a period of about {period:.3g}: rows {times[1] - times[0]:.3g} apart "
                f"alias it; --samples {int(np.ceil(4 * args.t_end / period)) + 1} resolves it, --plot draws it)"
            )
    if args.plot:
        api.plot(dense.to_xarray(), args.plot)
        _wrote(args.plot)
    return 1 if traj.status != "ok" else 0


def shortest_swing(t, y) -> float:
    """The shortest oscillation period among the states of a densely sampled run (twice the mean
    time between turning points), inf where none turns twice."""
    import numpy as np

    best = np.inf
    for column in np.asarray(y).T:
        turns = np.flatnonzero(np.diff(np.sign(np.diff(column[np.isfinite(column)]))) != 0)
        if len(turns) >= 2:
            best = min(best, 2 * (t[turns[-1]] - t[turns[0]]) / (len(turns) - 1))
    return float(best)


def cmd_fixedpoints(args) -> int:
    """Fixed points of the slow flow with their Routh-Hurwitz verdict (eq. 29-35), and the map's decision."""
    from . import api

    model = _slow_model(args)
    params = _params(args)
    search = _given(args, ("starts", "rh_rtol"))
    fps = api.fixed_points(model, params, **search)
    decision = api.slowflow_decision(model, params, fixed_points=fps, **_given(args, ("rh_rtol",)))
    verdict = api.CLASSES[decision["sf_class"]]
    if args.json:
        print_json(
            {
                "system": model.name,
                "count": len(fps),
                "fixed_points": [
                    {
                        "state": f.state,
                        "residual": f.residual,
                        "eigenvalues": [[e.real, e.imag] for e in f.eigenvalues],
                        "a": f.routh_hurwitz.a,
                        "h1": f.routh_hurwitz.h1,
                        "hurwitz": f.routh_hurwitz.hurwitz,
                        "verdict": f.routh_hurwitz.verdict,
                        "images": f.images,
                        "symmetry": f.symmetry,
                    }
                    for f in fps
                ],
                "map_verdict": verdict,
                "slowflow_lambda1": decision.get("sf_lambda1"),
                "slowflow_stderr": decision.get("sf_stderr"),
            },
            indent=1,
        )
        return 0
    orbit_count = sum(len(f.images) for f in fps)
    print(
        f"slow flow {model.name}: {len(fps) + orbit_count} fixed points from "
        f"{search.get('starts', _default(api.fixed_points, 'starts'))} seeded Newton starts"
        + (f", {len(fps)} up to its symmetries" if orbit_count else "")
    )
    for f in fps:
        rh = f.routh_hurwitz
        print(f"  ({', '.join(f'{v:.6g}' for v in f.state)})  residual {f.residual:.1e}")
        if f.images:
            print(f"    and {len(f.images)} more on its orbit under the slow flow's symmetry ({f.symmetry})")
        hurwitz = ", ".join(f"h{k + 2} {h:.4g}" for k, h in enumerate(rh.hurwitz))
        print(
            f"    a{len(rh.a) - 1}..a0 = {', '.join(f'{v:.6g}' for v in rh.a)}; h1 {rh.h1:.4g}"
            f"{', ' + hurwitz if hurwitz else ''} -> {rh.verdict} (zero below {rh.rh_rtol:g} relative)"
        )
        print(f"    eigenvalues: {', '.join(f'{e.real:.4g}{e.imag:+.4g}i' for e in f.eigenvalues)}")
    lam = decision.get("sf_lambda1", math.nan)
    how = (
        "Routh-Hurwitz at the smallest fixed point"
        if verdict == "stable_routh_hurwitz"
        else f"the slow flow's largest Lyapunov exponent {lam:.4g} +- {decision.get('sf_stderr', math.nan):.2g} "
        f"from the `{api.slow_start(model)}` start (Routh-Hurwitz does not find the smallest fixed point asymptotically stable)"
    )
    print(f"map verdict (docs/maps.md): {verdict}, by {how}")
    return 0


def cmd_trajectory(args) -> int:
    """One run of the full equations: printed or JSON samples, with --out its NetCDF and with
    --plot a time series, a phase portrait and (for a forced system) the stroboscopic section."""
    import numpy as np

    from . import api

    _check_plot(args.plot)
    out = None if args.out is None else api.output_file(args.out, ".nc")
    if not (args.t_end > 0 and args.samples >= 2 and 0 <= args.transient < args.t_end and args.section_periods >= 1):
        raise UsageError(
            f"need --t-end > 0, --samples >= 2, 0 <= --transient < --t-end and --section-periods >= 1, got "
            f"{args.t_end}, {args.samples}, {args.transient}, {args.section_periods}"
        )
    model = _model(args)
    for s in args.phase or ():
        if s not in model.states:
            raise UsageError(f"--phase: {s!r} is not a state of `{model.name}`; its states: {', '.join(model.states)}")
    params = _params(args)
    settings = _given(args, args.settings)
    traj = api.trajectory(model, np.linspace(0.0, args.t_end, args.samples), params, args.start, **settings)
    strobe = None
    if model.period(model.constants(params)) is not None:
        strobe = api.poincare_section(model, params, args.start, args.section_periods, args.transient, **settings)
    if args.json:
        d = traj.to_dict()
        d["strobe"] = None if strobe is None else strobe.y.tolist()
        print_json(d, indent=1)
    else:
        print(f"system {model.name}: status {traj.status} ({traj.message})")
        print("  " + " ".join(f"{h:>12}" for h in [model.manifest["time"], *model.state_labels]))
        step = max(1, len(traj.t) // 20)
        for t, row in zip(traj.t[::step], traj.y[::step]):
            print("  " + " ".join(f"{v:>12.6g}" for v in (t, *row)))
    ds = traj.to_xarray(strobe, args.transient)
    if out is not None:
        ds.attrs["history"] = " ".join(["robochaos", *args.argv])
        ds.to_netcdf(out, engine="scipy")
        _wrote(out)
    if args.plot:
        api.plot(ds, args.plot, phase=tuple(args.phase) if args.phase else None)
        _wrote(args.plot)
    return 0 if traj.status == "ok" else 1


def format_orbit(o) -> str:
    cycle = o.trivial is not None or o.status == "no_return"
    what = "limit cycle" if cycle else f"period-{o.period_multiple} orbit"
    shots = f", {o.segments} shooting segments" if o.segments > 1 else ""
    lines = [f"system {o.system}: {what}{shots}, status {o.status} ({o.message})"]
    if o.status not in ("no_period", "invalid_multiple"):
        lines.append(f"  residual {o.residual:.3g} after {o.iterations} Newton iterations; period {o.period:.6g}")
    if o.start_return == o.start_return:
        lines.append(
            f"  Newton's start: the run's closest return after {o.period_multiple} periods, {o.start_return:.3g} (relative)"
        )
    if not o.ok:
        return "\n".join(lines)
    lines.append(f"  state at t0 = {o.t0:g}: " + ", ".join(f"{lab} {v:.8g}" for lab, v in zip(o.state_labels, o.state)))
    lines.append(
        "  Floquet multipliers (modulus): "
        + ", ".join(
            f"{z.real:.6g}{z.imag:+.6g}i ({abs(z):.6g}){' trivial: along the flow' if j == o.trivial else ''}"
            for j, z in enumerate(o.multipliers)
        )
    )
    others = " of the nontrivial multipliers" if cycle else ""
    lines.append(f"  verdict: {o.verdict}{others} (boundary within {o.boundary_tol:g} of modulus 1)")
    if o.symmetric is not None:
        lines.append(
            f"  symmetric under the system's symmetry: {'yes' if o.symmetric else 'no'}"
            + (
                "; half-period map multipliers " + ", ".join(f"{z.real:.5g}{z.imag:+.5g}i" for z in o.half_multipliers)
                if o.symmetric
                else ""
            )
        )
    lines.append(
        "  harmonic amplitudes (j times the cycle's frequency 1/period, j = 0..):"
        if cycle
        else "  harmonic amplitudes (j/k of the forcing frequency, j = 0..):"
    )
    for lab, row in zip(o.state_labels, o.harmonics):
        lines.append(
            f"    {lab:>8}: "
            + " ".join(f"{v:.4g}" for v in row)
            + f"   max |{lab}| {o.amplitude[o.state_labels.index(lab)]:.5g}"
        )
    return "\n".join(lines)


def cmd_orbit(args) -> int:
    """Periodic orbits by shooting, with their Floquet multipliers."""
    from . import api

    _check_plot(args.plot)
    out = None if args.out is None else api.output_file(args.out, ".nc")
    model = _model(args)
    settings = {**_given(args, args.settings), **_given(args, ("period_multiple",))}
    search = _given(args, ("random", "radius"))
    if args.threads is not None and not search:
        raise UsageError("--threads takes a search: give --random N (one orbit is one shooting)")
    if search and (out or args.plot):
        raise UsageError(
            "--out and --plot take one orbit: leave out --random and --radius, or start from one of those found"
        )
    if search:
        found = api.orbits(model, _params(args), (args.start,), **search, threads=args.threads, **settings)
        if args.json:
            print_json({"orbits": [o.to_dict() for o in found]})
        else:
            k = settings.get("period_multiple", _default(api.orbits, "period_multiple"))
            starts = 1 + search.get("random", _default(api.orbits, "random"))
            print(f"{len(found)} distinct period-{k} orbits from {starts} starts")
            for o in found:
                print(format_orbit(o))
        return 0 if found else 1
    o = api.orbit(model, _params(args), args.start, **settings)
    if args.json:
        print_json(o.to_dict())
    else:
        print(format_orbit(o))
    if o.ok and (out or args.plot):
        ds = o.to_xarray(api.orbit_path(model, o))
        if out is not None:
            ds.attrs["history"] = " ".join(["robochaos", *args.argv])
            ds.to_netcdf(out, engine="scipy")
            _wrote(out)
        if args.plot:
            api.plot(ds, args.plot)
            _wrote(args.plot)
    return 0 if o.ok else (2 if o.status in ("no_period", "invalid_multiple") else 1)


def _box(text: str, flag: str = "--box") -> tuple[str, tuple[float, float]]:
    """--box (or --slice) NAME=LOW:HIGH."""
    name, _, span = text.partition("=")
    parts = span.split(":")
    try:
        lo, hi = (_number(v) for v in parts) if len(parts) == 2 else (None, None)
    except argparse.ArgumentTypeError:
        lo = hi = None
    if not name or lo is None or hi is None:
        raise UsageError(f"{flag} must be NAME=LOW:HIGH (a state and two numbers), got {text!r}")
    return name, (lo, hi)


FATE_LINES = {  # the fates other than an attractor, and what each means
    "neutral": " (each on its own neutral periodic orbit, a multiplier on the unit circle: a family, not an attractor)",
    "escaped": "",
    "undecided": "",
    "failed": "",
}


def format_census(res) -> str:
    """A census as a table: each attractor with its kind, period, exponents, basin fraction."""
    n = len(res.starts)
    count = len(res.attractors)
    lines = [f"{count} attractor{'' if count == 1 else 's'} from {n} starts of {res.system}"]
    for a, att in enumerate(res.attractors):
        what = f"period-{att.period_multiple} orbit" if att.kind == "periodic" else att.kind
        what += "" if att.attracting else " set, not attracting (contracts no phase volume)"
        sym = (
            ""
            if att.symmetric is None
            else (
                ", symmetric"
                if att.symmetric
                else f", image of #{att.image}"
                if att.image is not None
                else ", its image not found"
            )
        )
        extra = f", |mu| {_numbers(att.moduli)}" if att.moduli else f", stderr {att.stderr[0]:.2g}"
        extra += f"; {att.left} starts left it for another attractor" if att.left else ""
        if att.kind == "chaotic" and att.starts > att.stayed:
            extra += f"; {att.stayed} followed to chaos_samples stayed, {att.starts - att.stayed} ended on it confirmed"
        track = ", ".join(f"{k} {v:.4g}" for k, v in att.tracking_error.items())
        lines.append(
            f"  #{a} {what}: lambda1 {att.exponents[0]:.6g}{extra}; basin {att.fraction:.3f} +- "
            f"{att.fraction_stderr:.3f} ({att.starts} starts){sym}" + (f"; largest error {track}" if track else "")
        )
    for fate, text in FATE_LINES.items():
        if res.fates.count(fate):
            lines.append(f"  {fate}: {res.fates.count(fate)} starts{text}")
    settled = [t for t in res.transient if t == t]
    if settled:
        lines.append(
            f"  transient to the attractor: median {statistics.median(settled):.6g}, "
            f"90 % {sorted(settled)[int(0.9 * (len(settled) - 1))]:.6g}, longest {max(settled):.6g}"
        )
    left = [t for t, p in zip(res.transient, res.passed) if p >= 0]
    if left:
        lines.append(
            f"  wandered on a chaotic set, then settled: {len(left)} starts, after a median {statistics.median(left):.6g}"
        )
    return "\n".join(lines)


def cmd_attractors(args) -> int:
    """Every attractor at one parameter point (each start followed until its fate is known), or
    continued along one parameter given as FROM:TO:COUNT."""
    from . import api

    _check_plot(args.plot)
    model = _model(args)
    values = _params(args)
    swept = [n for n, v in values.items() if str(v).count(":") == 2]
    if len(swept) > 1:
        raise UsageError(f"give one parameter as FROM:TO:COUNT (the one swept), got {len(swept)}: {', '.join(swept)}")
    text = values.pop(swept[0]) if swept else None
    try:
        values = {n: _number(v) for n, v in values.items()}
    except argparse.ArgumentTypeError as exc:
        raise UsageError(f"a parameter value {exc}") from None
    if text is None and args.plot is not None:
        raise UsageError("--plot draws attractors along a parameter: give one as FROM:TO:COUNT")
    common = dict(
        box=dict(_box(b) for b in args.box) or None,
        threads=args.threads,
        progress=not args.quiet,
        out=args.out,
        **_given(args, args.settings),
    )
    if text is not None:
        along = api.attractors_along(model, swept[0], text, values, **common)
        _wrote(args.out)
        if args.plot is not None:
            lo, hi = min(along.values), max(along.values)
            diagram = api.bifurcation_diagram(
                model, swept[0], f"{lo}:{hi}:{4 * len(along.values)}", values, threads=args.threads
            )
            along.plot(args.plot, diagram=diagram)
            _wrote(args.plot)
        print(format_along(along))
        return 0
    res = api.attractors(model, values, args.state or None, **common)
    _wrote(args.out)
    print_json(res.to_dict()) if args.json else print(format_census(res))
    return 0 if res.attractors else 1


def _wrote(path: Path | None):
    """Say on stderr that `path` was written (nothing where none was asked for)."""
    if path is not None:
        print(f"wrote {path}", file=sys.stderr)


def format_along(along) -> str:
    """Attractors along a parameter: per value, each identity's kind and basin fraction."""
    fractions = along.fractions()
    lines = [f"{along.identities} attractors along {along.name} of {along.system} (identity: kind, basin fraction)"]
    for v, res, ids, row in zip(along.values, along.censuses, along.ids, fractions):
        parts = []
        for att, i in sorted(zip(res.attractors, ids), key=lambda e: e[1]):
            kind = f"period-{att.period_multiple}" if att.kind == "periodic" else att.kind
            parts.append(f"#{i} {kind} {row[i]:.3f}")
        undecided = f", undecided {res.undecided}" if res.undecided else ""
        lines.append(f"  {along.name} = {v:.6g}: " + "; ".join(parts) + undecided)
    return "\n".join(lines)


def cmd_basins(args) -> int:
    """A basin image over two states with its basin entropies."""
    from . import api

    _check_plot(args.plot)
    if len(args.slice) != 2:
        raise UsageError(f"give two --slice NAME=LOW:HIGH (the image's x and y), got {len(args.slice)}")
    (xn, xr), (yn, yr) = (_box(b, "--slice") for b in args.slice)
    model = _model(args)
    res = api.basins(
        model,
        _params(args),
        (xn, *xr),
        (yn, *yr),
        resolution=args.resolution,
        base=args.base,
        box=args.entropy_box,
        threads=args.threads,
        progress=not args.quiet,
        out=args.out,
        **_given(args, args.settings),
    )
    _wrote(args.out)
    if args.plot is not None:
        res.plot(args.plot)
        _wrote(args.plot)
    if args.json:
        print_json({k: v for k, v in res.to_xarray().attrs.items() if k != "versions"})
        return 0
    print(format_census(res.census))
    verdict = "fractal" if res.fractal else "not shown fractal"
    print(
        f"  basin entropy S_b {res.entropy:.4f}, boundary basin entropy S_bb {res.boundary_entropy:.4f} "
        f"over {res.boundary_boxes} of {res.boxes} boxes of {res.box}x{res.box} (ln 2 = 0.6931), "
        f"uncertainty exponent {res.uncertainty_exponent:.3f}: {verdict}"
    )
    return 0


def _continued(args) -> tuple[str, tuple[float, float], dict]:
    """(the parameter continued, (from, to), the fixed values) from the spellings and --param."""
    values = _params(args)
    ranges = [n for n, v in values.items() if ":" in v]
    if len(ranges) != 1:
        raise UsageError(
            f"give exactly one parameter as FROM:TO (the one continued), got {len(ranges)}"
            + (f": {', '.join(ranges)}" if ranges else " (e.g. --param Kv=4:0.5)")
        )
    name = ranges[0]
    parts = values.pop(name).split(":")
    try:
        span = tuple(_number(p) for p in parts)
        fixed = {n: _number(v) for n, v in values.items()}
    except argparse.ArgumentTypeError as exc:
        raise UsageError(f"a parameter value {exc}") from None
    if len(span) != 2 or span[0] == span[1]:
        raise UsageError(f"`{name}` must be FROM:TO with two different numbers, got {':'.join(parts)!r}")
    return name, span, fixed


def cmd_continue(args) -> int:
    """Pseudo-arclength continuation of periodic orbits (or slow-flow fixed points) in one parameter."""
    from . import api

    name, span, fixed = _continued(args)
    curve = None if args.curve is None else _curve_arg(args)
    if args.scheduler is not None:  # refused before any work, as map's
        if curve is None:
            raise UsageError("--scheduler runs the curves on Dask: give --curve NAME=FROM:TO with it")
        api.make_backend(args.threads, args.scheduler)
    system = _system(args)
    settings = {**_given(args, args.settings), **_given(args, ("period_multiple",))}
    stem = Path(system).stem if args.system else system
    out = api.output_file(args.out or Path("out") / f"continue_{stem}_{args.kind}_{name}.nc", ".nc")  # before any work
    branches = api.continuation(
        system,
        name,
        span,
        fixed,
        kind=args.kind,
        start=args.start,
        variant=args.variant,
        switch=not args.no_switch,
        out=out,
        command=" ".join(["robochaos", *args.argv]),
        progress=True,
        threads=args.threads,
        **settings,
    )
    if args.json:
        print_json(
            {
                "branches": [
                    {
                        "status": b.status,
                        "message": b.message,
                        "period_multiple": b.period_multiple,
                        "points": len(b.values),
                        "values": b.values,
                        "stable": b.stable,
                        "events": [e.to_dict() for e in b.events],
                    }
                    for b in branches
                ]
            }
        )
    else:
        for i, b in enumerate(branches):
            what = {"orbit": f"period-{b.period_multiple} orbits", "cycle": "limit cycles"}.get(b.kind, "fixed points")
            if b.kind == "cycle" and b.values:
                what += f" (period {b.states[0][-1]:.6g} to {b.states[-1][-1]:.6g})"
            rng = f"{b.values[0]:.6g} to {b.values[-1]:.6g}" if b.values else "none"
            print(f"branch {i}: {what}, {len(b.values)} points, {name} {rng}: {b.status} ({b.message})")
            for e in b.events:
                nf = (
                    f"; {e.criticality}, coefficient {e.coefficient:.4g} +- {e.coefficient_accuracy:.1g}"
                    if e.criticality
                    else ""
                )
                print(f"  {e.kind} at {name} = {e.value:.8g} (located to {e.accuracy:.1g}{nf})")
        print(f"wrote {out} (.csv, .events.csv, .png, .meta.json)", file=sys.stderr)
    if curve is not None:
        return _curves(args, system, branches, out, settings, *curve, span)
    return 0 if branches[0].status in ("ok", "max_points", "unstable") else 1


def _curve_arg(args) -> tuple[str, tuple[float, float]]:
    """`--curve NAME=FROM:TO`, checked before any work."""
    name, _, text = args.curve.partition("=")
    parts = text.split(":")
    try:
        span = tuple(_number(p) for p in parts)
    except argparse.ArgumentTypeError as exc:
        raise UsageError(f"--curve {exc}") from None
    if not name or len(span) != 2 or span[0] == span[1]:
        raise UsageError(f"--curve must be NAME=FROM:TO with two different numbers, got {args.curve!r}")
    return name, (span[0], span[1])


def _curves(args, system, branches, out: Path, settings: dict, name: str, span, free_span) -> int:
    """`continue --curve NAME=FROM:TO`: each event's curve in the continued parameter and NAME, the
    continued parameter kept within its own span."""
    from . import api

    path = out.with_name(f"{out.stem}_curves_{name}.nc")
    curve_settings = {k: v for k, v in settings.items() if k != "period_multiple"}
    curves = api.bifurcation_curves(
        system,
        branches,
        name,
        span,
        free_span=free_span,
        variant=args.variant,
        out=path,
        command=" ".join(["robochaos", *args.argv]),
        progress=True,
        threads=args.threads,
        scheduler=args.scheduler,
        **curve_settings,
    )
    if not curves:
        print("no fold, period doubling or pitchfork on the branches: no curve to follow", file=sys.stderr)
        return 1
    for i, c in enumerate(curves):
        rng = f"{name} {min(c.values):.6g} to {max(c.values):.6g}" if c.values else "no points"
        print(
            f"curve {i}: {c.kind} from branch {c.origin['branch']} ({c.free} = {c.origin[c.free]:.8g}), "
            f"{len(c.values)} points, {rng}: {c.status} ({c.message})"
        )
        for e in c.events:
            print(
                f"  {e['kind']} at {name} = {e[name]:.8g}, {c.free} = {e[c.free]:.8g} (located to {e['accuracy']:.1g})"
            )
    print(f"wrote {path} (.csv, .events.csv, .png, .meta.json)", file=sys.stderr)
    return 0 if all(c.status in ("ok", "max_points") for c in curves) else 1


def cmd_diagram(args) -> int:
    """The stroboscopic bifurcation diagram over one parameter, lambda1 beneath, continued branches over it."""
    from . import api

    values = _params(args)
    swept = [n for n, v in values.items() if v.count(":") == 2]
    if len(swept) != 1:
        raise UsageError("give exactly one parameter as FROM:TO:COUNT (the one swept), e.g. --param Kv=4:0.5:120")
    name = swept[0]
    text = values.pop(name)
    try:
        fixed = {n: _number(v) for n, v in values.items()}
    except argparse.ArgumentTypeError as exc:
        raise UsageError(f"a parameter value {exc}") from None
    system = _system(args)
    stem = Path(system).stem if args.system else system
    out = api.output_file(args.out or Path("out") / f"diagram_{stem}_{name}.nc", ".nc")  # before any work
    args.journal = f"{out}.journal"
    branches = None
    if args.branches:  # the values checked first: the continuation is work
        a, b, _ = text.split(":")
        api.grid({name: f"{min(a, b, key=float)}:{max(a, b, key=float)}:{_}" if _numeric(a, b) else text})
        branches = api.continuation(
            system,
            name,
            (float(a), float(b)),
            fixed,
            start=args.start,
            out=out.with_name(out.stem + "_branches.nc"),
            threads=args.threads,
        )
    ds = api.bifurcation_diagram(
        system,
        name,
        text,
        fixed,
        start=args.start,
        out=out,
        branches=branches,
        threads=args.threads,
        progress=not args.quiet,
        fresh=args.fresh,
        command=" ".join(["robochaos", *args.argv]),
        **_given(args, args.settings),
    )
    for b in branches or []:
        for e in b.events:
            print(f"{e.kind} at {name} = {e.value:.8g} (period-{b.period_multiple} branch)")
    print(f"wrote {out} (.csv, .meta.json, .png){' and the branches beside it' if branches else ''}", file=sys.stderr)
    return 0 if ds.sizes[name] else 1


def _numeric(*texts) -> bool:
    try:
        [float(t) for t in texts]
    except ValueError:
        return False
    return True


def _single(text) -> bool:
    """A value that names one number (a fixed parameter), not a list or a range (an axis)."""
    try:
        _number(str(text))
    except argparse.ArgumentTypeError:
        return False
    return True


def _map_axes(args, builtin: bool) -> tuple[list[tuple[str, str]], dict]:
    """The map's axes (name, values text) and fixed parameters. A robot's spelling (--kp, --kv,
    --omega, --e) with one value fixes the parameter and one with several is an axis, in the
    paper's order; then every --axis in order. With no axis, a built-in robot takes the paper's
    grid over the gains not fixed (both fixed: the one point, its gains as axes)."""
    from . import api

    spelled = _spelled(args)
    held = _given_params(args) + [t for t in spelled if _single(t[1])]
    given = [t for t in spelled if not _single(t[1])] + [(*api.parse_assignment(a), f"--axis {a}") for a in args.axis]
    _once(held + given)  # a name given twice, in any two spellings, is refused naming both
    fixed, axes = _once(held), list(_once(given).items())
    if not axes:
        if not builtin:
            raise UsageError("give the map's axes: --axis NAME=start:stop:count (1 to 4 parameters of the system)")
        axes = [(n, v) for n, v in PAPER_GRID if n not in fixed] or [(n, fixed.pop(n)) for n, _ in PAPER_GRID]
    return axes, fixed


def cmd_map(args) -> int:
    """A chaos map over 1 to 4 parameters of any system: slow flow, full equations or both."""
    from . import api

    _check_plot(args.plot)
    system = _system(args)
    builtin = args.system is None
    if args.out is not None:  # before any work: the system's derivation may take minutes
        args.out = api.output_file(args.out, ".nc")
    method = args.method or ("both" if builtin else "full")
    settings = _given(args, args.settings)
    axes, fixed = _map_axes(args, builtin)
    job = api.sweep(
        system,
        dict(axes),
        fixed,
        method=method,
        variant=args.variant,
        start=args.start,
        **settings,
    )
    out = args.out or Path("out") / f"map_{job.system_name}.nc"
    args.journal = f"{out}.journal"
    ds = api.run_sweep(
        job,
        out,
        threads=args.threads,
        scheduler=args.scheduler,
        progress=not args.quiet,
        fresh=args.fresh,
        command=" ".join(["robochaos", *args.argv]),
    )
    for prefix, what, names in (
        ("sf", "slow flow", api.CLASSES),
        ("full", "full equations", api.CLASSES),
        ("fl", "period-1 orbit", api.FLOQUET_CLASSES),
    ):
        if api.keys.field(prefix, "class") in ds:
            cls = ds[api.keys.field(prefix, "class")].values
            counts = {name: int((cls == k).sum()) for k, name in enumerate(names)}
            print(f"{what}: " + ", ".join(f"{n} {v}" for n, v in counts.items() if v))
    print(f"wrote {out}, {out.with_suffix('.csv')}, {out.with_suffix('.meta.json')}")
    if args.plot:
        api.plot(ds, args.plot)
        _wrote(args.plot)
    return 0


def cmd_plot(args) -> int:
    """A picture of a result file (map, diagram, continuation, curves, trajectory, orbit)."""
    from . import api

    target = args.out or args.file.with_suffix(".png")
    _check_plot(target, "--out")
    options: dict = {}
    if args.var:
        options["variables"] = args.var
    if args.sel:
        options["select"] = {n: _number(v) for n, v in (api.parse_assignment(a) for a in args.sel)}
    if args.state:
        options["state"] = args.state
    if args.phase:
        options["phase"] = tuple(args.phase)
    ds = api.result_dataset(args.file)  # read once
    if args.over:  # a continuation over a diagram; a diagram under attractors along a parameter
        options["diagram" if ds.attrs.get("robochaos_result") == "attractors_along" else "branches"] = args.over
    api.plot(ds, target, **options)
    _wrote(target)
    return 0


def cmd_figures(args) -> int:
    from .study.report import main_job

    return main_job(args.out, quick=args.quick, threads=args.threads)


def cmd_audit(args) -> int:
    """The appendix audit (sympy and the kernels): out/audit.md and out/audit.json."""
    from .audit.report import main as audit

    return audit(args.out)


def _add_variant(p):
    from . import api

    p.add_argument(
        "--variant",
        choices=api.builtin_variants(),
        default=None,
        help="a built-in robot's slow flow: the paper's ordering and resonances, the consistent ones "
        "(docs/mms.md), or the paper's printed formulas, typos included (docs/audit.md); default paper",
    )


def _settings_group(p, title: str, classes: dict):
    """One option per setting of the settings classes (label -> class: a method's name, or "" for a
    command's own), made from their fields (type, choices, help, unit, bounds, default): the
    default is None, so that only the options given are passed and the API's defaults apply; the
    help names each label's default where they differ."""
    g = p.add_argument_group(title)
    seen: dict = {}
    for label, cls in classes.items():
        for o in cls.options():
            seen.setdefault(o.name, (o, {}))[1][label] = o.default
    for name, (o, defaults) in seen.items():
        first = next(iter(defaults.values()))
        others = ", ".join(f"{lab}: {_show(v)}" for lab, v in defaults.items() if v != first and lab)
        owners = "" if len(defaults) == len(classes) else f"[{', '.join(defaults)}] "
        g.add_argument(
            o.flag,
            dest=name,
            type=_number if o.type is float else int,
            choices=o.choices,
            default=None,
            help=owners
            + o.describe().replace(f"; default {_show(first)}", "")
            + f"; default {_show(first)}"
            + (f" ({others})" if others else ""),
        )
    return list(seen)


def _add_threads(p, what: str = "worker threads") -> None:
    """--threads, defaulting (None) to the API's: the cores the process may use."""
    p.add_argument(
        "--threads", type=int, default=None, help=f"{what}; default the cores this process may use (its CPU affinity)"
    )


def _add_scheduler(p, what: str) -> None:
    """--scheduler: Dask's address (docs/distributed.md)."""
    p.add_argument(
        "--scheduler",
        default=None,
        help=f"{what}: tcp://HOST:PORT (a running scheduler) or local:N (N worker processes here); docs/distributed.md",
    )


def _show(value) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _given(args, names) -> dict:
    """The settings among `names` given on the command line."""
    return {n: getattr(args, n) for n in names if getattr(args, n, None) is not None}


def _default(function, name):
    """The API's default of a keyword of `function`, for a help text (typed once, in the API)."""
    return inspect.signature(function).parameters[name].default


def parser() -> argparse.ArgumentParser:
    from . import api

    ap = Parser(prog="robochaos", description="Chaos and tracking in feedback-controlled robots.")
    ap.add_argument("--version", action="version", version=f"robochaos {api.__version__}")
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("lyap", help="Lyapunov spectrum of the full equations at one set of parameters")
    _add_system_options(p)
    p.set_defaults(
        settings=_settings_group(
            p, "integration (times in the model's time, tau for the robots)", {"": api.LyapunovSettings}
        )
    )
    p.add_argument("--exponents", type=int, default=None, help="how many exponents (default: all)")
    p.add_argument(
        "--start",
        default="rest",
        help="starting state: rest (all zeros), desired (on the desired trajectory), "
        "or comma-separated values; default %(default)s",
    )
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.set_defaults(func=cmd_lyap)

    c = sub.add_parser("coefficients", help="every named slow-flow coefficient (J121, ...) at one parameter set")
    _add_system_options(c, slow=True)
    _add_variant(c)
    c.add_argument("--json", action="store_true", help="print as JSON")
    c.set_defaults(func=cmd_coefficients)

    s = sub.add_parser("slowflow", help="integrate the slow flow (eq. 27/28) from a start")
    _add_system_options(s, slow=True)
    _add_variant(s)
    s.add_argument(
        "--start",
        default="small",
        help="values of the states (x,y,z,w for the robot), rest or small (all 0.01); default small",
    )
    s.add_argument("--t-end", type=_number, default=200.0, help="end time (tau); default %(default)s")
    s.add_argument("--samples", type=int, default=21, help="output times; default %(default)s")
    s.set_defaults(settings=_settings_group(s, "integration", {"": api.IntegrationSettings}))
    s.add_argument("--plot", type=Path, help="write a PNG of the trajectory")
    s.add_argument("--json", action="store_true", help="print as JSON")
    s.set_defaults(func=cmd_slowflow)

    fp = sub.add_parser("fixedpoints", help="fixed points of the slow flow and their Routh-Hurwitz verdict")
    _add_system_options(fp, slow=True)
    _add_variant(fp)
    fp.add_argument(
        "--starts", type=int, default=None, help=f"seeded Newton starts; default {_default(api.fixed_points, 'starts')}"
    )
    fp.add_argument(
        "--rh-rtol",
        type=_number,
        default=None,
        help="a Hurwitz quantity below this times its terms' size counts as zero (indeterminate); "
        f"default {_default(api.fixed_points, 'rh_rtol')}",
    )
    fp.add_argument("--json", action="store_true", help="print as JSON")
    fp.set_defaults(func=cmd_fixedpoints)

    mp = sub.add_parser("map", help="chaos map over 1 to 4 parameters of any system, by any map method")
    _add_system_options(mp, axes=True)
    mp.add_argument(
        "--start",
        default="rest",
        help="the full equations' start, as for lyap: rest, a start the system names, or comma-separated "
        "values; default %(default)s (the slow flow starts from its `small` state)",
    )
    registered = api.map_methods()
    mp.add_argument(
        "--method",
        choices=[*registered, *api.METHOD_ALIASES],
        default=None,
        help="; ".join(f"{n}: {m.description}" for n, m in registered.items())
        + "; "
        + "; ".join(f"{n}: {' and '.join(parts)}" for n, parts in api.METHOD_ALIASES.items())
        + "; default both for a built-in robot, full for a system file",
    )
    _add_variant(mp)
    mp.add_argument(
        "--out", type=Path, help="NetCDF output (.nc); a .csv and .meta.json go beside it; default out/map_<system>.nc"
    )
    _add_threads(mp)
    _add_scheduler(mp, "run on Dask")
    mp.add_argument("--fresh", action="store_true", help="discard finished points of an earlier run of this output")
    mp.add_argument("--quiet", action="store_true", help="no progress line")
    mp.add_argument(
        "--plot",
        type=Path,
        help="also draw the map (PNG, PDF, SVG): each method's classes in a legend and its largest exponent; "
        "`robochaos plot FILE` draws a written map again",
    )
    mp.set_defaults(
        settings=_settings_group(
            mp,
            "the methods' settings (each method takes its own and refuses the others)",
            {n: m.settings for n, m in registered.items()},
        )
    )
    mp.set_defaults(func=cmd_map)

    tr = sub.add_parser(
        "trajectory",
        help="one run of the full equations: samples, and a time series, phase "
        "portrait and stroboscopic Poincare section (--plot)",
    )
    _add_system_options(tr)
    tr.add_argument("--start", default="rest", help="starting state, as for lyap; default %(default)s")
    tr.add_argument("--t-end", type=_number, default=600.0, help="end time (model time); default %(default)s")
    tr.add_argument(
        "--transient",
        type=_number,
        default=api.LYAPUNOV_DEFAULTS["transient"],
        help="time left out of the phase portrait and the section (the Lyapunov transient); default %(default)s",
    )
    tr.add_argument("--samples", type=int, default=6001, help="output times; default %(default)s")
    tr.set_defaults(settings=_settings_group(tr, "integration", {"": api.IntegrationSettings}))
    tr.add_argument(
        "--phase",
        nargs=2,
        metavar=("X", "Y"),
        help="the two states of the phase portrait and the section (default the first and the one n/2 after it)",
    )
    tr.add_argument(
        "--section-periods",
        type=int,
        default=500,
        help="forcing periods in the stroboscopic section, from the transient on (a run of its own, "
        "past --t-end where needed); default %(default)s",
    )
    tr.add_argument("--plot", type=Path, help="write the three panels (PNG, PDF, SVG)")
    tr.add_argument("--out", type=Path, help="write the run and its section as NetCDF (.nc; `robochaos plot` draws it)")
    tr.add_argument("--json", action="store_true", help="print the samples (and the section) as JSON")
    tr.set_defaults(func=cmd_trajectory)

    o = sub.add_parser("orbit", help="periodic orbit by shooting, with its Floquet multipliers (forced systems)")
    _add_system_options(o)
    o.add_argument(
        "--start", default="rest", help="start of the transient before shooting, as for lyap; default %(default)s"
    )
    o.add_argument(
        "--period-multiple",
        type=int,
        default=None,
        help=f"k: an orbit of k forcing periods; default {_default(api.orbit, 'period_multiple')}",
    )
    o.add_argument(
        "--random",
        type=int,
        default=None,
        help=f"also search from N seeded random states (coexisting orbits); default {_default(api.orbits, 'random')}",
    )
    o.add_argument(
        "--radius",
        type=_number,
        default=None,
        help=f"random states in [-radius, radius]; default {_default(api.orbits, 'radius')}",
    )
    o.set_defaults(settings=_settings_group(o, "shooting", {"": api.OrbitSettings}))
    o.add_argument("--json", action="store_true", help="print as JSON")
    o.add_argument(
        "--out", type=Path, help="write the orbit (its path over one period, multipliers, harmonics) as NetCDF (.nc)"
    )
    _add_threads(o, "worker threads of a --random search (the same orbits for any count)")
    o.add_argument("--plot", type=Path, help="draw the orbit (PNG, PDF, SVG): path, multipliers, harmonics")
    o.set_defaults(func=cmd_orbit)

    at = sub.add_parser("attractors", help="every attractor at one parameter point, with basin fractions")
    _add_system_options(at, ranges="FROM:TO:COUNT")
    at.add_argument(
        "--state",
        action="append",
        default=[],
        help="a start (a name or comma-separated numbers), repeatable: in place of rest, the named and the random starts",
    )
    at.add_argument("--box", action="append", default=[], help="NAME=LOW:HIGH, the random starts' range of a state")
    _add_threads(at)
    at.set_defaults(settings=_settings_group(at, "census", {"": api.CensusSettings}))
    at.add_argument("--out", type=Path, help="write the census (or the sweep) as NetCDF")
    at.add_argument(
        "--plot",
        type=Path,
        help="draw the attractors along the swept parameter over its stroboscopic bifurcation diagram (from rest, at 4 times the values; PNG, PDF, SVG)",
    )
    at.add_argument("--quiet", action="store_true", help="no progress line")
    at.add_argument("--json", action="store_true", help="print as JSON")
    at.set_defaults(func=cmd_attractors)

    bs = sub.add_parser("basins", help="a basin image over two states, with its basin entropies")
    _add_system_options(bs)
    bs.add_argument(
        "--slice", action="append", default=[], help="NAME=LOW:HIGH, twice: the image's x and y states and ranges"
    )
    bs.add_argument("--resolution", type=int, default=_default(api.basins, "resolution"), help="starts along each side")
    bs.add_argument("--base", help="the state the other states are held at: a start's name or comma-separated numbers")
    bs.add_argument(
        "--entropy-box", type=int, default=_default(api.basins, "box"), help="the basin entropy's box, starts per side"
    )
    _add_threads(bs)
    bs.set_defaults(settings=_settings_group(bs, "census", {"": api.CensusSettings}))
    bs.add_argument("--out", type=Path, help="write the image and its census as NetCDF")
    bs.add_argument("--plot", type=Path, help="draw the image (PNG, PDF, SVG)")
    bs.add_argument("--quiet", action="store_true", help="no progress line")
    bs.add_argument("--json", action="store_true", help="print the entropies as JSON")
    bs.set_defaults(func=cmd_basins)

    ct = sub.add_parser(
        "continue",
        help="continue periodic orbits (or slow-flow fixed points) in one parameter, "
        "with folds, period doublings, Neimark-Sacker, pitchfork and Hopf points",
    )
    _add_system_options(ct, slow=True, ranges="FROM:TO")
    _add_variant(ct)
    ct.add_argument(
        "--kind",
        choices=("orbit", "fixed_point", "cycle"),
        default="orbit",
        help="orbit: periodic orbits of the full equations; fixed_point: fixed points of the slow flow; "
        "cycle: limit cycles of an autonomous system (the period an unknown); default %(default)s",
    )
    ct.add_argument(
        "--start",
        default="rest",
        help="orbit, cycle: start of the transient for the first orbit or cycle; fixed_point: "
        "the first fixed point's state (default the smallest found)",
    )
    ct.add_argument(
        "--period-multiple",
        type=int,
        default=None,
        help=f"orbits of k forcing periods; default {_default(api.continuation, 'period_multiple')}",
    )
    ct.add_argument(
        "--no-switch", action="store_true", help="do not follow the branches born at period doublings and pitchforks"
    )
    ct.set_defaults(settings=_settings_group(ct, "continuation", {"": api.ContinuationSettings}))
    ct.add_argument(
        "--out",
        type=Path,
        help="NetCDF output (.nc); .csv, .events.csv, .png and .meta.json beside it; default "
        "out/continue_<system>_<kind>_<parameter>.nc",
    )
    ct.add_argument("--json", action="store_true", help="print the branches as JSON")
    ct.add_argument(
        "--curve",
        metavar="NAME=FROM:TO",
        help="then follow each fold, period doubling and pitchfork found in the continued parameter and NAME, "
        "NAME from its value towards both ends of FROM:TO, each way until NAME or the continued parameter leaves "
        "its span (robochaos.bifurcation_curves); files <out>_curves_NAME.*",
    )
    _add_threads(ct, "switched branches (and curves, --curve) continued at once")
    _add_scheduler(ct, "follow the curves (--curve) on Dask")
    ct.set_defaults(func=cmd_continue)

    dg = sub.add_parser(
        "diagram", help="stroboscopic bifurcation diagram over one parameter, with lambda1 and the continued branches"
    )
    _add_system_options(dg, ranges="FROM:TO:COUNT")
    dg.add_argument("--start", default="rest", help="start of every run, as for lyap; default %(default)s")
    dg.add_argument(
        "--branches",
        action="store_true",
        help="also continue the period-1 orbit from the first value (robochaos continue) and draw its branches",
    )
    dg.add_argument("--out", type=Path, help="NetCDF output (.nc); default out/diagram_<system>_<parameter>.nc")
    _add_threads(dg)
    dg.add_argument("--fresh", action="store_true", help="discard finished points of an earlier run of this output")
    dg.add_argument("--quiet", action="store_true", help="no progress line")
    dg.set_defaults(
        settings=_settings_group(
            dg, "the samples and the exponent", {m.name: m.settings for m in api.method_parts("strobe")}
        )
    )
    dg.set_defaults(func=cmd_diagram)

    a = sub.add_parser("audit", help="audit the paper's appendix formulas against the derivation (out/audit.md)")
    a.add_argument("--out", type=Path, default=Path("out"), help="output folder; default %(default)s")
    a.set_defaults(func=cmd_audit)

    pl = sub.add_parser(
        "plot", help="draw a result file: a map, diagram, continuation, curves, trajectory or orbit (.nc)"
    )
    pl.add_argument("file", type=Path, help="a NetCDF file robochaos wrote")
    pl.add_argument("--out", type=Path, help="the image (PNG, PDF, SVG); default the file's name with .png")
    pl.add_argument("--var", action="append", default=[], help="a map's variable to draw, repeatable; default each "
                    "method's class and largest exponent")  # fmt: skip
    pl.add_argument("--sel", action="append", default=[], metavar="AXIS=VALUE",
                    help="a map's axis past the second held at its value nearest VALUE (default its first)")  # fmt: skip
    pl.add_argument("--state", help="the state drawn (a diagram's samples, a continuation's amplitude)")
    pl.add_argument("--phase", nargs=2, metavar=("X", "Y"), help="a trajectory's or an orbit's two states")
    pl.add_argument(
        "--over",
        type=Path,
        help="a continuation file (.nc) to lay over a diagram, or a diagram (.nc) under attractors along a parameter",
    )
    pl.set_defaults(func=cmd_plot)

    f = sub.add_parser("figures", help="the paper's figures and tables into a folder (the main job)")
    f.add_argument("--out", type=Path, default=Path("out"), help="output folder; default %(default)s")
    f.add_argument(
        "--quick",
        action="store_true",
        help="coarse settings and draft figures (100 dpi PNG, no PDF) for a first look (about 40 s on 2 cores)",
    )
    _add_threads(f, "worker threads of every map, census and curve (the numbers are the same for any count)")
    f.set_defaults(func=cmd_figures)
    for command in sub.choices.values():
        command.add_argument(
            "--preview",
            action="store_true",
            help="run on the plain-Python kernels, without compiling (the same numbers, "
            "about 200 times slower): a first look at a new system",
        )
    return ap


_NEGATIVE = re.compile(r"-\.?\d")


def _join_negative_values(argv: list[str]) -> list[str]:
    """`--e -0.9:-0.1:9` as `--e=-0.9:-0.1:9`: argparse takes a value that starts with '-' for an option."""
    out: list[str] = []
    for arg in argv:
        if out and _NEGATIVE.match(arg) and out[-1].startswith("--") and "=" not in out[-1]:
            out[-1] = f"{out[-1]}={arg}"
        else:
            out.append(arg)
    return out


def main(argv=None) -> int:
    argv = _join_negative_values(list(sys.argv[1:] if argv is None else argv))
    previous = signal.signal(signal.SIGTERM, _terminated) if _main_thread() else None
    args = None
    try:
        ap = parser()
        args, extra = ap.parse_known_args(argv)
        if extra:
            prog = f"robochaos {args.command}"
            raise UsageError(f"unrecognized arguments: {' '.join(extra)} (`{prog} --help` lists the options)", prog)
        args.argv = argv
        if not args.preview:
            return args.func(args)
        from . import api

        with api.preview():
            print("robochaos: preview: plain-Python kernels, nothing compiled (slower)", file=sys.stderr)
            return args.func(args)
    except KeyboardInterrupt as exc:  # Ctrl-C or SIGTERM
        how, code = ("terminated (SIGTERM)", 143) if isinstance(exc, Terminated) else ("interrupted", 130)
        kept = getattr(args, "journal", None)
        print(
            f"robochaos: {how}; "
            + (
                f"finished points are kept in {kept}: run the same command again to resume"
                if kept
                else "nothing was written"
            ),
            file=sys.stderr,
        )
        return code
    except RobochaosError as exc:  # bad input, outputs, scheduler, build: the message says what
        print(f"{getattr(exc, 'prog', 'robochaos')}: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"robochaos: error: {where}{exc.strerror or exc}", file=sys.stderr)
        return 1
    except Exception:
        traceback.print_exc()
        print(
            f"robochaos: this is a bug in robochaos {__version__}, not in your input: please report it with "
            "the command and the traceback above",
            file=sys.stderr,
        )
        return BUG
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


if __name__ == "__main__":
    sys.exit(main())
