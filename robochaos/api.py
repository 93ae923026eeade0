"""The Python API: load a system, then compute with it. `import robochaos` exports these.

A system is a built-in name (`"pd"`, `"model"`: `robochaos.builtin_systems()`), a path to a
system file (a Python file defining `system = System(...)` and, for slow flows,
`problem = MMSProblem(...)`), a `System` or `MMSProblem` object built in the session, a generated
folder, or an already loaded `Model`. Files and objects are derived with sympy once and cached
by content; the built-in systems need no sympy at all. docs/api.md is a worked session.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from .base.errors import RobochaosError
from .base.paths import output_file
from .base.paths import output_folder as _output_folder
from .base.preview import preview
from .base.provenance import __version__
from .runtime import keys, methods, registry
from .runtime.attractor_sweep import AttractorSweep
from .runtime.attractor_sweep import attractors_along as _attractors_along
from .runtime.attractors import DEFAULTS as CENSUS_DEFAULTS
from .runtime.attractors import Attractor, Census, CensusSettings, census
from .runtime.backends import Threads, available_cores, make_backend
from .runtime.basins import BOX as BASIN_BOX
from .runtime.basins import Basins
from .runtime.basins import basins as _basins
from .runtime.branches import Branches
from .runtime.continuation import (
    Branch,
    ContinuationSettings,
    Curve,
    Event,
    continue_cycles,
    continue_fixed_points,
    continue_orbits,
)
from .runtime.continuation import bifurcation_curves as _bifurcation_curves
from .runtime.continuation import check as check_continuation
from .runtime.curves import Curves
from .runtime.dataset import flat as _flat
from .runtime.grid import Grid, parse_assignment, parse_axis
from .runtime.journal import OutputLock
from .runtime.lyapunov import DEFAULTS as LYAPUNOV_DEFAULTS
from .runtime.lyapunov import LyapunovResult, LyapunovSettings, lyapunov_spectrum
from .runtime.methods import CLASSES, FLOQUET_CLASSES, STATUSES, MapMethod, slow_start, slowflow_point
from .runtime.model import Model, ParameterError, load_model
from .runtime.model import load_slow_flow as _builtin_slow_flow
from .runtime.orbit import ORBIT_DEFAULTS, OrbitSettings, PeriodicOrbit, periodic_orbit, periodic_orbits
from .runtime.progress import Progress
from .runtime.settings import IntegrationSettings
from .runtime.stability import N_STARTS, RH_RTOL, SEED, FixedPoint
from .runtime.stability import fixed_points as _fixed_points
from .runtime.sweep import MAP_DEFAULTS, Sweep, run
from .runtime.trajectory import Trajectory
from .runtime.trajectory import trajectory as _trajectory

if TYPE_CHECKING:
    import xarray

FLOQUET_MAP_DEFAULTS = methods.FloquetMapSettings.defaults()

# What the calls accept: a system is a built-in name, a system file (.py), a generated folder, a Model,
# or a System / MMSProblem object (derived on first use); a start a start's name or a state vector;
# an axis a sequence of values or the text `start:stop:count` / `a,b,c`.
SystemLike = str | Path | Model | Any
Start = str | Sequence[float] | np.ndarray
Values = str | Sequence[float] | np.ndarray
Axes = Mapping[str, Values]


def builtin_systems() -> list[str]:
    """The names and aliases of the built-in systems (from generated/index.json)."""
    return registry.names()


def builtin_variants() -> list[str]:
    """The slow-flow variants of the built-in systems, and those other packages provide (the audit's
    `printed`: the paper's printed formulas)."""
    return list(dict.fromkeys([*registry.variants(), *_variant_plugins()]))


def _resolve(system: SystemLike, kind: str, builtin) -> Model:
    """A Model as it is; a built-in name through `builtin(name)`; a system file (a path ending in
    .py, or any existing file: derive refuses what is not Python) derived as `kind` (its `system`
    or the slow flow of its `problem`); a generated folder; else an object to derive."""
    if isinstance(system, Model):
        return system
    if isinstance(system, str) and system in registry.names():
        return builtin(system)
    if isinstance(system, (str, Path)) and not (Path(system).suffix == ".py" or Path(system).is_file()):
        return load_model(str(system))
    from .derive import pipeline

    if isinstance(system, (str, Path)):
        return Model(pipeline.derived_file(system, kind))
    return Model((pipeline.derived_system if kind == "system" else pipeline.derived_problem)(system))


def load(system: SystemLike) -> Model:
    """The compiled full equations of `system`.

    Parameters
    ----------
    system : str, path, System or Model
        A built-in name, a system file (`.py`, defining `system`), a `System` object, a generated
        folder, or a Model (returned as it is).

    Returns
    -------
    Model
        Its manifest (`parameter_names`, `states`, `units`, ...) and compiled kernels.

    Examples
    --------
    >>> import robochaos
    >>> robochaos.load("pd").parameter_names[-3:]
    ['Kp', 'Kv', 'Omega']
    """
    return _resolve(system, "system", load_model)


VARIANT_PLUGINS = "robochaos.slow_flow_variants"  # the entry-point group of slow-flow variants from outside


def _variant_plugins() -> dict:
    """Slow-flow variants that other packages provide (the audit's `printed`: the paper's printed
    formulas), by name: entry points of VARIANT_PLUGINS, loaded only when one is asked for."""
    from importlib.metadata import entry_points

    return {ep.name: ep for ep in entry_points(group=VARIANT_PLUGINS)}


def load_slow_flow(system: SystemLike, variant: str | None = None) -> Model:
    """The compiled slow flow (multiple scales) of `system`.

    Parameters
    ----------
    system : str, path, MMSProblem or Model
        A built-in name (its slow flow `variant`), a file defining `problem = MMSProblem(...)`, an
        `MMSProblem` object, a generated slow-flow folder, or a Model.
    variant : str, optional
        A built-in's variant (`paper` or `consistent` for the robots; default: the registry's), or
        one another package provides through the entry points `robochaos.slow_flow_variants`: the
        audit's `printed` for the robots, the paper variant's slow flow with the coefficients of the
        paper's printed formulas, typos included (robochaos.audit.recipe; imports sympy).

    Returns
    -------
    Model
        The slow flow: states (x1, y1, ...: the amplitudes' Cartesian parts), its coefficients as
        derived constants.
    """
    if variant is not None and not (isinstance(system, str) and system in registry.names()):
        raise ParameterError(
            f"`variant` is for the built-in systems ({', '.join(registry.names())}); "
            f"a file or object has one slow flow, got variant {variant!r}"
        )
    plugins = _variant_plugins()
    if variant in plugins and variant not in registry.variants():
        return plugins[variant].load()(system)
    return _resolve(system, "slowflow", lambda name: _builtin_slow_flow(name, variant))


def lyapunov(
    system: SystemLike,
    params: dict | None = None,
    start: Start = "rest",
    *,
    exponents: int | None = None,
    record: bool = False,
    seeds: Sequence[dict] | None = None,
    **settings: Any,
) -> LyapunovResult:
    """The Lyapunov spectrum of the full equations (Benettin's method on the variational equations).

    Parameters
    ----------
    system : anything `load` takes
    params : dict, optional
        Parameter values by name; the others keep their defaults.
    start : str or sequence of float
        `rest` (all zeros), a start the system names (`desired` for the robots), or n numbers.
    exponents : int, optional
        How many exponents (default: all n).
    record : bool
        Keep the running exponents after every re-orthonormalisation (`running_t`, `running`), for plots.
    seeds : sequence of dict, optional
        Stable orbits of nearby parameter points, {"state", "time", "period_multiple", "period"}
        (a run's `end_orbit` with the forcing period there): where the run looks chaotic and reaches
        no stable attractor, Newton from each seeks a stable orbit beside it (verdict
        chaotic_or_transient, the orbit in `coexisting`), as a map does from a point's neighbours.
    **settings
        t_end, transient, rtol, atol, qr_interval, blocks, max_norm, max_steps, settle_time, ...
        (runtime.lyapunov.DEFAULTS; times in the model's time, tau = Omega t for the robots).

    Returns
    -------
    LyapunovResult
        `exponents` (per unit of the model's time, largest first, length `exponents`), `stderr`,
        `exponents_per_second`, `verdict`, `status` and `message`, `tracking_error`, ...
    """
    return lyapunov_spectrum(
        load(system),
        params,
        start,
        exponents=exponents,
        record=record,
        seeds=None if seeds is None else list(seeds),
        **settings,
    )


def trajectory(
    system: SystemLike,
    times: Sequence[float] | np.ndarray,
    params: dict | None = None,
    start: Start = "rest",
    **settings: Any,
) -> Trajectory:
    """The states sampled at `times` by the compiled integrator.

    Parameters
    ----------
    system : anything `load` takes, or a slow flow from `load_slow_flow`
    times : array_like, shape (k,)
        Increasing times in the model's time; the run starts at times[0].
    params, start : as for `lyapunov`
    **settings
        rtol, atol, max_norm, max_steps (defaults: LYAPUNOV_DEFAULTS).

    Returns
    -------
    Trajectory
        `t` (k,), `y` (k, n), `status`, `message`; rows past a failure are NaN.
    """
    return _trajectory(load(system), times, params, start, **settings)


def poincare_section(
    system: SystemLike,
    params: dict | None = None,
    start: Start = "rest",
    periods: int = 500,
    transient: float = 0.0,
    **settings: Any,
) -> Trajectory:
    """The stroboscopic Poincaré section of a forced system: the state once per forcing period T,
    at the `periods` multiples of T from the first one at or after `transient` (the run starts at
    0 from `start`). A ParameterError where the system declares no forcing period. Settings as for
    `trajectory`."""
    model = load(system)
    T = model.period(model.constants(params))
    if T is None:
        raise ParameterError(f"`{model.name}` declares no forcing period: it has no stroboscopic section")
    if not (isinstance(periods, (int, np.integer)) and periods >= 1 and transient >= 0):
        raise ParameterError(f"need periods >= 1 (an integer) and transient >= 0, got {periods!r}, {transient!r}")
    first = math.ceil(transient / T - 1e-12)
    kt = T * np.arange(first, first + periods)
    at = kt if kt[0] > 0 else kt[1:]  # the start itself is the section's first point where it is one
    run = _trajectory(model, np.concatenate([[0.0], at]), params, start, **settings)
    keep = slice(1, None) if kt[0] > 0 else slice(None)
    return Trajectory(**{**run.__dict__, "t": run.t[keep], "y": run.y[keep]})


def orbit_path(system: SystemLike, orbit: PeriodicOrbit, samples: int = 400, **settings: Any) -> Trajectory:
    """A found orbit over one period from its state at t0, at `samples` times (for its plot and
    `orbit.to_xarray(path)`); settings as for `trajectory`, by default the orbit's tolerances."""
    if not orbit.ok:
        raise ParameterError(f"the orbit was not found ({orbit.status}): it has no path to draw")
    model = load(system)
    times = np.linspace(orbit.t0, orbit.t0 + orbit.period, max(int(samples), 2))
    return _trajectory(model, times, orbit.parameters, orbit.state[: model.n], **settings)


def image_file(path: str | Path) -> Path:
    """`path` as an image to write: its folder exists and its suffix names a format matplotlib
    writes (PNG, PDF, SVG, ...); an OutputError naming both otherwise."""
    from .runtime.plots.style import image_path

    return image_path(path)


def result_dataset(source: Any) -> xarray.Dataset:
    """The Dataset of a result: a NetCDF file the tool wrote (read whole, the file closed), a
    Dataset, or a result object with `to_xarray()`."""
    from .runtime import plots

    if isinstance(source, (str, Path)):
        return plots.open_result(source)
    if hasattr(source, "data_vars"):
        return source
    if hasattr(source, "to_xarray"):
        return source.to_xarray()
    raise ParameterError(f"not a result: a file, a Dataset or an object with to_xarray(), got {type(source).__name__}")


def plot(source: Any, path: str | Path | None = None, *, pyplot: bool = False, **options: Any) -> Any:
    """A picture of any result: a file the tool wrote (map, diagram, continuation, curves,
    trajectory, orbit: NetCDF), its Dataset, or a result object with `to_xarray()`; written to
    `path` where given (the format its suffix names). Returns the matplotlib Figure.

    Options by kind: a map's `variables` (default each `*_class` and `*_lambda1`) and `select`
    ({axis: value} for the axes past the second); a diagram's `state` and `branches` (a
    continuation's Dataset); a continuation's `state`; a trajectory's or orbit's `phase` (two
    states); attractors along a parameter's `state` and `diagram` (a strobe map over it).
    Classes are drawn as categories with a legend, units from the file. `pyplot`: make the
    figure through matplotlib.pyplot (shown by `plt.show()`, a notebook or Sphinx's plot
    directive); by default it is a Figure of its own, drawn on any thread.

    Examples
    --------
    >>> robochaos.plot("out/map_pd.nc", "map.png")  # doctest: +SKIP
    >>> robochaos.plot(robochaos.trajectory("pd", t, {"Kp": 54}), "run.png")  # doctest: +SKIP
    """
    import inspect

    from .runtime import plots

    target = None if path is None else image_file(path)  # checked before the drawing
    ds = result_dataset(source)
    for over in ("branches", "diagram"):  # a file or a result laid over the picture
        if isinstance(options.get(over), (str, Path)) or hasattr(options.get(over), "to_xarray"):
            options[over] = result_dataset(options[over])
    kind = plots.kind_of(ds)
    allowed = [p for p in inspect.signature(plots.DRAWERS[kind]).parameters if p != "ds"]
    extra = sorted(set(options) - set(allowed))
    if extra:
        raise ParameterError(
            f"the file holds a {kind}: {', '.join(extra)} do not apply to it (a {kind} takes {', '.join(allowed) or 'none'})"
        )
    with plots.style.through_pyplot(pyplot):
        fig = plots.draw(ds, **options)
    if target is not None:
        plots.save(fig, target)
    return fig


def coefficients(system: SystemLike, params: dict | None = None, variant: str | None = None) -> dict:
    """Every named constant of a slow flow (omega_k, c_jk, F, sigma, J121, ...) at `params`, from
    the generated constants.py (the kernels' expressions in plain Python: no compiler, so a first
    look takes a second, not a build).

    Returns
    -------
    dict
        name -> value, in the order of the kernels' constant vector (parameters first).
    """
    model = load_slow_flow(system, variant)
    try:
        values = model.constants_uncompiled(params)
    except FileNotFoundError:  # a folder generated before constants.py existed: the kernels have them
        values = model.constants(params)
    return dict(zip(model.manifest["constants"], values.tolist()))


def fixed_points(
    system: SystemLike,
    params: dict | None = None,
    variant: str | None = None,
    *,
    starts: int = N_STARTS,
    seed: int = SEED,
    rh_rtol: float = RH_RTOL,
) -> list[FixedPoint]:
    """The slow flow's fixed points from `starts` seeded Newton runs, smallest amplitude first, each
    with its residual, eigenvalues and Routh-Hurwitz verdict (paper eq. 29-35, any size).

    Returns
    -------
    list of FixedPoint
        `state` (n,), `residual`, `eigenvalues`, `routh_hurwitz` (`a`, `h1`, `hurwitz`, `verdict`).
    """
    return _fixed_points(load_slow_flow(system, variant), params, starts=starts, seed=seed, rh_rtol=rh_rtol)


def orbit(
    system: SystemLike,
    params: dict | None = None,
    start: Start = "rest",
    *,
    period_multiple: int = 1,
    symmetric: bool = False,
    **settings: Any,
) -> PeriodicOrbit:
    """The period-k orbit of a periodically forced system (System.period) reached from `start`:
    shooting on x(t0 + kT) - x(t0) after `transient_periods` forcing periods, with the monodromy
    matrix from the compiled variational equations. Of an autonomous system (no System.period),
    the limit cycle reached after `transient_time`: its period an unknown, fixed in phase by the
    Poincare condition, its trivial multiplier (along the flow) named in `trivial`
    (runtime/cycles.py). `segments` > 1: multiple shooting, of either. `return_periods` N > 0:
    Newton starts from the state of N forcing periods after the transient that comes back closest
    after k periods (an unstable orbit inside a chaotic set; docs/orbits.md).

    Parameters
    ----------
    system : anything `load` takes
    params, start : as for `lyapunov`
    period_multiple : int
        k, for an orbit of k forcing periods (k >= 1).
    symmetric : bool
        Seek a symmetric orbit first, by Newton on the half-period map (half the integration; the
        full period where none converges, k is even or the system declares no such symmetry).
    **settings
        rtol, atol, tol, max_iter, transient_periods, transient_rtol, transient_atol,
        max_start_residual, boundary_tol, harmonics, samples, max_norm, max_steps, segments,
        return_periods, transient_time, max_period (ORBIT_DEFAULTS).

    Returns
    -------
    PeriodicOrbit
        `status` (ok, not_converged with the residual and iterations, no_period, invalid_multiple,
        integration_failed, no_return: an autonomous run that never came back) and `message`;
        `state` at t0, `period`, `residual`, `iterations`, `multipliers` (largest modulus first),
        `moduli`, `verdict` (stable, unstable, boundary within `boundary_tol`; a cycle's from its
        nontrivial multipliers), `trivial`, `symmetric` and `half_multipliers`, `harmonics`,
        `amplitude`, `segments`, `start_return` (the close return's distance, relative; NaN
        without return_periods).
    """
    return periodic_orbit(load(system), params, start, period_multiple=period_multiple, symmetric=symmetric, **settings)


def output_folder(path: str | Path) -> Path:
    """`path` as a folder that exists and can be written (made if missing), checked by writing a
    file there before any work: an OutputError naming it otherwise (what the main job and every
    command writing into a folder check first)."""
    return _output_folder(path)


def _netcdf_path(out) -> Path | None:
    """An `out` NetCDF path, checked before the work (None: nothing written)."""
    return None if out is None else output_file(out, ".nc")


def _written(result, path: Path | None):
    """`result`, its `to_xarray()` written to `path` first where one is given."""
    if path is not None:
        result.to_xarray().to_netcdf(path, engine="scipy")
    return result


def attractors(
    system: SystemLike,
    params: dict | None = None,
    states: Sequence[Start] | None = None,
    *,
    box: Mapping[str, tuple[float, float]] | None = None,
    threads: int | None = None,
    progress: bool = False,
    out: str | Path | None = None,
    **settings: Any,
) -> Census:
    """Every attractor at one parameter point: a census of starts, each followed on the
    stroboscopic section until its fate is known (runtime/attractors.py, docs/attractors.md).

    Parameters
    ----------
    system : anything `load` takes
    params : dict, optional
        Parameter values by name; the others keep their defaults.
    states : sequence of starts, optional
        The starts (start names or states); default rest, the system's named starts and
        `starts` seeded random states in `box`.
    box : dict, optional
        {state: (low, high)} of the random starts; the others from `default_box` (about the
        desired motion where the system names one: +-pi for a state in rad, +-1 otherwise).
    threads : int, optional
        Threads following the starts (default all cores); the census is the same for any number.
    progress : bool
        A progress line on stderr.
    out : path, optional
        Write `to_xarray()` there as NetCDF (the path is checked before any work).
    **settings
        starts, seed, chunk, max_samples, chaos_after, match_tol, match_samples, sample_time,
        lyap_samples, rtol, atol, max_norm, max_steps (CENSUS_DEFAULTS).

    Returns
    -------
    Census
        `attractors` (kind, section points, exponents, multipliers' moduli, tracking error,
        symmetry, starts, basin fraction and its standard error), per start its fate, attractor and
        transient time; `to_xarray()`.
    """
    bounds, path = None if box is None else dict(box), _netcdf_path(out)
    res = census(
        load(system),
        params,
        None if states is None else list(states),
        box=bounds,
        threads=threads,
        progress=progress,
        **settings,
    )
    return _written(res, path)


def attractors_along(
    system: SystemLike,
    name: str,
    values: Values,
    params: dict | None = None,
    *,
    box: Mapping[str, tuple[float, float]] | None = None,
    threads: int | None = None,
    progress: bool = False,
    out: str | Path | None = None,
    **settings: Any,
) -> AttractorSweep:
    """Attractors continued along one parameter with their basin fractions: the census at each
    value, seeded from the attractors of the value before, an attractor continuing the one whose
    seed ends on it (runtime/attractor_sweep.py, docs/attractors.md).

    Parameters
    ----------
    system : anything `load` takes
    name : str
        The parameter swept.
    values : sequence or text
        Its values in order: a sequence, `FROM:TO:COUNT` (either way) or `a,b,c`.
    params : dict, optional
        The other parameters' values.
    box, threads, progress, out, **settings
        As for `attractors`.

    Returns
    -------
    AttractorSweep
        `censuses` (one per value), `ids` (each attractor's identity), `fractions()`,
        `to_xarray()` (per value and identity) and `plot(path)`.
    """
    bounds, path = None if box is None else dict(box), _netcdf_path(out)
    along = _attractors_along(
        load(system), name, values, params, box=bounds, threads=threads, progress=progress, **settings
    )
    return _written(along, path)


def basins(
    system: SystemLike,
    params: dict | None,
    x: tuple[str, float, float],
    y: tuple[str, float, float],
    *,
    resolution: int | tuple[int, int] = 200,
    base: Start | None = None,
    box: int = BASIN_BOX,
    threads: int | None = None,
    progress: bool = False,
    out: str | Path | None = None,
    **settings: Any,
) -> Basins:
    """A basin image: starts on a grid of two states, the others held at `base`, each start's
    attractor by the census, and the basin entropy and boundary basin entropy (Daza et al. 2016)
    that say whether the boundary is fractal (runtime/basins.py, docs/attractors.md).

    Parameters
    ----------
    system : anything `load` takes
    params : dict or None
        Parameter values by name; the others keep their defaults.
    x, y : (state, low, high)
        The two states of the slice and their ranges (x across, y up).
    resolution : int or (int, int)
        Starts along x and y (default 200 x 200).
    base : start, optional
        The state the other states are held at (a start's name or a state); default the system's
        `desired` start, else rest.
    box : int
        The entropy's box, in starts along each side (default 5, Daza et al.'s).
    threads, progress, out, **settings
        As for `attractors`.

    Returns
    -------
    Basins
        `labels` (the attractor's index per start; -1 undecided, -2 escaped, -3 failed), `census`,
        `entropy`, `boundary_entropy`, `fractal`; `to_xarray()` and `plot(path)`.
    """
    path = _netcdf_path(out)
    image = _basins(
        load(system),
        params,
        tuple(x),
        tuple(y),
        resolution=resolution,
        base=base,
        box=box,
        threads=threads,
        progress=progress,
        **settings,
    )
    return _written(image, path)


def orbits(
    system: SystemLike,
    params: dict | None = None,
    starts: Sequence[Start] = ("rest",),
    *,
    random: int = 0,
    radius: float = 1.0,
    seed: int = SEED,
    period_multiple: int = 1,
    threads: int | None = None,
    **settings: Any,
) -> list[PeriodicOrbit]:
    """Coexisting period-k orbits: `orbit` from each of `starts` and from `random` seeded states
    uniform in [-radius, radius]^n, on `threads` threads (default: the cores this process may
    use; the same orbits for any count); the distinct ones found, stable first."""
    return periodic_orbits(
        load(system),
        params,
        starts,
        random=random,
        radius=radius,
        seed=seed,
        period_multiple=period_multiple,
        threads=threads,
        **settings,
    )


def continuation(
    system: SystemLike,
    parameter: str,
    span: tuple[float, float],
    params: dict | None = None,
    *,
    kind: str = "orbit",
    start: Start | Event = "rest",
    variant: str | None = None,
    period_multiple: int = 1,
    switch: bool = True,
    out: str | Path | None = None,
    command: str = "",
    progress: bool = False,
    threads: int | None = None,
    **settings: Any,
) -> Branches:
    """Pseudo-arclength continuation in one parameter, with bifurcations detected and located.

    Parameters
    ----------
    system : anything `load` takes (kind "orbit"); anything `load_slow_flow` takes (kind "fixed_point")
    parameter : str
        The parameter continued.
    span : (start value, end value)
        From where (the first solution is found there) to where.
    params : dict, optional
        The other parameters' values.
    kind : "orbit", "fixed_point" or "cycle"
        Periodic orbits of the full equations (folds, period doublings, Neimark-Sacker points,
        symmetry-breaking pitchforks; with `switch`, the branches born at period doublings and
        pitchforks are continued too), fixed points of a slow flow or any autonomous system
        (folds, Hopf points), or an autonomous system's limit cycles (the period among the
        unknowns; folds, period doublings, Neimark-Sacker points; no switching yet).
    start : the full equations' start for the first orbit or cycle (as for `orbit`), or the fixed
        point's state (default: the smallest one found); for kind "cycle" also a Hopf Event of a
        fixed-point branch of the same system: the branch of the cycles born there, from the
        event's value (span's first value is then ignored) to span's second.
    out : path, optional
        Write out (.nc), out.csv, out.events.csv and out.png.
    progress : bool
        A line on stderr as each branch of orbits is done (the switched ones too).
    threads : int, optional
        Orbits: the switched branches on a thread pool of this many (default: every core), each
        started as soon as its event is located; the same branches, bit for bit, on one thread.
    **settings
        ORBIT_DEFAULTS and continuation.CONTINUATION_DEFAULTS (ds, ds_min, ds_max, max_points,
        corrector_iter, locate_tol, fd_step).

    Returns
    -------
    list of Branch
        `values`, `states`, `spectra`, `stable`, `amplitude`, `first_harmonic`, `events` (each
        an Event: `kind`, `value`, `state`, `spectrum`, `accuracy`), `status`, `message`.
    """
    a, b = _span(span)
    if kind not in ("orbit", "fixed_point", "cycle"):
        raise ParameterError(f"kind must be 'orbit', 'fixed_point' or 'cycle', got {kind!r}")
    check_continuation(settings, "orbit" if kind == "cycle" else kind)
    out = _netcdf_path(out)
    with OutputLock(out) if out is not None else contextlib.nullcontext():
        if kind == "orbit":
            model = load(system)
            branches = continue_orbits(
                model,
                parameter,
                a,
                b,
                params,
                start,
                period_multiple=period_multiple,
                switch=switch,
                progress=progress,
                threads=threads,
                **settings,
            )
        elif kind == "cycle":
            model = load(system)
            branches = continue_cycles(model, parameter, a, b, params, start, **settings)
        else:
            model = load_slow_flow(system, variant)
            state = None if isinstance(start, str) and start == "rest" else model.start(start, model.constants(params))
            branches = continue_fixed_points(model, parameter, a, b, params, state, **settings)
        record = {
            "kind": kind,
            "span": [a, b],
            "period_multiple": period_multiple,
            "start": start
            if isinstance(start, str)
            else {"hopf": start.value}
            if isinstance(start, Event)
            else list(start),
            **settings,
        }
        if out is not None:
            from .runtime import branches as files

            files.write(branches, model, record, out, command)
    return Branches(branches, model, record)


def bifurcation_curves(
    system: SystemLike,
    branches: Sequence[Branch],
    parameter: str,
    span: tuple[float, float],
    *,
    kinds: Sequence[str] | None = None,
    free_span: tuple[float, float] | None = None,
    variant: str | None = None,
    out: str | Path | None = None,
    command: str = "",
    progress: bool = False,
    threads: int | None = None,
    scheduler: str | None = None,
    **settings: Any,
) -> Curves:
    """The curves in two parameters of the folds, period doublings, pitchforks and Neimark-Sacker
    points of orbits (or the folds and Hopf points of a slow flow's fixed points) that `continuation` located: each
    event's curve, `parameter` continued from the branch's value to
    both ends of `span` with the branch's own parameter solved for (a minimally augmented system,
    docs/orbits.md), each way until one of the two leaves its span.

    Parameters
    ----------
    system : the system the branches are of (anything `load` takes; `load_slow_flow` with
        `variant` for fixed-point branches)
    branches : list of Branch
        From `continuation`; every event of a kind in `kinds` starts a curve.
    parameter : str
        The second parameter, continued; the branches' value of it (their `fixed`, or its
        default) must lie in `span`.
    span : (from, to)
        The range of `parameter` the curves cover.
    kinds : the events followed, default all: "fold", "period_doubling", "pitchfork",
        "neimark_sacker" (orbits), "fold", "hopf" (fixed points)
    free_span : (from, to), optional
        Where the branches' parameter may go (e.g. the continuation's span, or gains >= 0);
        default unbounded.
    out : path, optional
        Write out (.nc), out.csv, out.png and out.meta.json.
    progress : bool
        A line on stderr as each curve is done.
    threads : int, optional
        Curves followed at once on a thread pool, default every core; the curves are the same
        whatever the count (an event on a curve already followed starts none, in the events' order).
    scheduler : str, optional
        Follow them on Dask instead (tcp://HOST:PORT or local:N, as `chaos_map`): the same curves.
    **settings
        ORBIT_DEFAULTS and the continuation settings; `ds_max` defaults to a hundredth of the span.

    Returns
    -------
    list of Curve
        Per curve `kind`, `origin` (the event), `values` (`parameter`), `free_values` (the
        branches' parameter), `states`, `spectra`, `stable` (every other multiplier inside the
        unit circle), `status` and `message`.

    Examples
    --------
    >>> b = continuation("pd", "Kv", (2.6, 2.45), {"Kp": 54}, start=[0.1, 0, 0, 0], switch=False)  # doctest: +SKIP
    >>> c = bifurcation_curves("pd", b, "Kp", (30, 80), kinds=["period_doubling"], free_span=(0.5, 4))  # doctest: +SKIP
    """
    a, b = _span(span)
    out = _netcdf_path(out)
    slow = bool(branches) and all(br.kind == "fixed_point" for br in branches)
    model = load_slow_flow(system, variant) if slow else load(system)
    with OutputLock(out) if out is not None else contextlib.nullcontext():
        free = None if free_span is None else _span(free_span)
        curves = _bifurcation_curves(
            model,
            list(branches),
            parameter,
            (a, b),
            kinds,
            free,
            progress=progress,
            threads=threads,
            scheduler=scheduler,
            **settings,
        )
        record = {"span": [a, b], "free_span": None if free is None else list(free), "kinds": kinds and list(kinds)}
        if out is not None and curves:
            from .runtime import curves as files

            files.write(curves, model, {**record, **settings}, out, command)
    return Curves(curves, model, {**record, **settings})


def thread_count(threads: int | None = None) -> int:
    """The worker threads a call with `threads` uses: the number checked (a BackendError names a
    bad one), or by default the cores this process may use (`available_cores`)."""
    return Threads(threads).workers


def draw_curves(
    ax: Any, curves: Sequence[Curve] | xarray.Dataset, colours: dict | None = None, lw: float = 1.6
) -> None:
    """Draw continued bifurcation curves (`Curve`s, or a curves file's Dataset) on a matplotlib axes, the continued parameter across and
    the free one up, so that they lie over a map of the same plane (`chaos_map`'s, transposed as
    `pcolormesh(kp, kv, values.T)` draws it).

    Each kind in a colour of its own (`colours`: a colour by kind, e.g. {"pitchfork": "k"}, over
    matplotlib's cycle), solid where the orbit is stable but for the critical multiplier and
    dashed elsewhere, the event each started from as a circle, the codimension-2 points marked
    and named in the legend's labels.

    Examples
    --------
    >>> fig, ax = plt.subplots()  # doctest: +SKIP
    >>> draw_curves(ax, bifurcation_curves("pd", branches, "Kp", (30, 80)))  # doctest: +SKIP
    """
    from .runtime.plots import curves as drawing

    drawing.draw_on(ax, curves if hasattr(curves, "data_vars") else list(curves), colours, lw)


def _span(span) -> tuple[float, float]:
    """(from, to) as two different finite numbers, or a ParameterError naming `span`."""
    try:
        if isinstance(span, str):
            raise TypeError
        a, b = (float(v) for v in span)
    except (TypeError, ValueError):
        raise ParameterError(f"`span` must be a pair of numbers (from, to), such as (4, 0.5), got {span!r}") from None
    if not (math.isfinite(a) and math.isfinite(b) and a != b):
        raise ParameterError(f"`span` must be two different finite numbers (from, to), got ({a!r}, {b!r})")
    return a, b


def bifurcation_diagram(
    system: SystemLike,
    parameter: str,
    values: Values,
    params: dict | None = None,
    *,
    start: Start = "rest",
    out: str | Path | None = None,
    branches: Sequence[Branch] | None = None,
    state: str | None = None,
    threads: int | None = None,
    scheduler: str | None = None,
    progress: bool = False,
    replace_stale: bool = False,
    fresh: bool = False,
    command: str = "robochaos.bifurcation_diagram",
    **settings: Any,
) -> xarray.Dataset:
    """The stroboscopic bifurcation diagram over one parameter: `chaos_map(..., method="strobe")`
    (the state once per forcing period after `strobe_transient` periods, for `strobe_periods`
    periods, and the largest Lyapunov exponent), in parallel on the map backends, resumable.

    `values` are the parameter's values (a sequence, or text FROM:TO:COUNT in either direction);
    `replace_stale`, `fresh`, `threads`, `scheduler`, `progress` as for `chaos_map`.
    With `out` (.nc) the map's files and a PNG (out.png: the samples of `state`, default the first,
    over the parameter, lambda1 beneath, and `branches` from `continuation` laid over) are written,
    as one set. Returns the map's Dataset.
    """
    model = load(system)
    if isinstance(values, str) and values.count(":") == 2:  # FROM:TO:N in either direction
        a, b, n = values.split(":")
        with contextlib.suppress(ValueError):  # the grid names a value that is not a number
            if float(a) > float(b):
                values = f"{b}:{a}:{n}"
    vals = np.sort(grid({parameter: values}).values(parameter))
    if out is not None:
        out = output_file(out, ".nc")
    job = sweep(model, {parameter: vals}, params, method="strobe", start=start, **settings)

    png = None if out is None else out.with_suffix(".png")

    def plot(ds, files):  # called only where the files are written (out given)
        from .runtime import plots
        from .runtime.branches import to_dataset

        over = to_dataset(list(branches), model, {}) if branches else None
        if png is not None:
            files.add(png, lambda tmp: plots.save(plots.diagram.draw(ds, state, over), tmp))

    return run(
        job,
        out,
        backend=make_backend(threads, scheduler),
        progress=progress,
        replace_stale=replace_stale,
        fresh=fresh,
        command=command,
        also=plot,
    )


METHOD_ALIASES = methods.ALIASES  # names for methods run together: both = slowflow and full


def method_parts(name: str) -> tuple[MapMethod, ...]:
    """The methods a map named `name` runs (an alias's, each after its companions: strobe runs full)."""
    try:
        return methods.parts(name)
    except methods.MethodError as exc:
        raise ParameterError(str(exc)) from None


def map_methods() -> dict[str, MapMethod]:
    """The registered map methods by name (runtime/methods/), each with its `settings` class,
    `description` and fields; the aliases (`both`) are not in it."""
    return dict(methods.METHODS)


def register_method(method: MapMethod) -> MapMethod:
    """Add a map method (an object implementing runtime/methods/base.py's MapMethod: name, prefix,
    model, settings, fields, check, point, ...): `chaos_map`, `sweep` and `robochaos map --method`
    take it at once (docs/architecture.md works one through). On Dask, each worker must register
    it too (import the module that does it)."""
    try:
        return methods.register(method)
    except methods.MethodError as exc:
        raise ParameterError(str(exc)) from None


def slowflow_decision(
    system: SystemLike,
    params: dict | None = None,
    variant: str | None = None,
    *,
    fixed_points: Sequence[FixedPoint] | None = None,
    **settings: Any,
) -> dict:
    """The slow-flow map's decision at one point (its sf_* record: the class, the fixed point,
    a_n..a_0, the Hurwitz determinants and, where Routh-Hurwitz does not decide, the slow flow's
    exponent), from `fixed_points` already found (default: the map's own search)."""
    return slowflow_point(load_slow_flow(system, variant), params, settings, fixed_points)


def grid(axes: Axes, params: dict | None = None) -> Grid:
    """A map's grid: `axes` name -> values (a sequence, or text `start:stop:count` / `a,b,c`), in order
    (the last varies fastest), and fixed parameter values `params`."""
    if not hasattr(axes, "items"):
        raise ParameterError(f"`axes` must be a mapping name -> values, got {type(axes).__name__}")
    return Grid(
        tuple(
            (str(n), parse_axis(v, str(n)) if isinstance(v, str) else tuple(np.atleast_1d(v).tolist()))
            for n, v in axes.items()
        ),
        tuple((params or {}).items()),
    )


def sweep(
    system: SystemLike,
    axes: Axes,
    params: dict | None = None,
    *,
    method: str = "full",
    variant: str | None = None,
    slow_flow: SystemLike | None = None,
    start: Start = "rest",
    rh_rtol: float | None = None,
    **settings: Any,
) -> Sweep:
    """The sweep `chaos_map` runs (for `describe()`, `key`, or running it on a backend of your own)."""
    roles = {m.model for m in method_parts(method)}
    full = load(system) if "full" in roles else None
    slow = None
    if "slow" in roles:
        slow = load_slow_flow(slow_flow if slow_flow is not None else system, variant if slow_flow is None else None)
    return Sweep(grid(axes, params), method, full=full, slow=slow, settings=settings, rh_rtol=rh_rtol, start=start)


def flatten(ds: xarray.Dataset) -> xarray.Dataset:
    """A map's Dataset with each vector (keys.VECTORS: sf_fp, fl_mult, fl_harmonic, st, ...) split
    into one variable per element, named as the CSV's columns (sf_fp_x, fl_mult1_re,
    fl_harmonic1_theta1, st_theta1_0): for scripts written against the flat names."""
    return _flat(ds)


def chaos_map(
    system: SystemLike,
    axes: Axes,
    params: dict | None = None,
    *,
    method: str = "full",
    variant: str | None = None,
    slow_flow: SystemLike | None = None,
    start: Start = "rest",
    rh_rtol: float | None = None,
    out: str | Path | None = None,
    threads: int | None = None,
    scheduler: str | None = None,
    progress: bool = False,
    replace_stale: bool = False,
    fresh: bool = False,
    command: str = "robochaos.chaos_map",
    **settings: Any,
) -> xarray.Dataset:
    """A chaos map: every point of a grid over the system's own parameters, as an `xarray.Dataset`.

    Parameters
    ----------
    system : anything `load` takes
    axes : mapping name -> values
        1 to 4 parameters of the system; values a sequence or text `start:stop:count` / `a,b,c`.
    params : dict, optional
        Fixed values of other parameters.
    method : str
        A registered map method (`map_methods()`; `register_method` adds one) or an alias:
        full: the largest Lyapunov exponent of the full equations from `start`; slowflow: the
        paper's rule (fixed points, Routh-Hurwitz, then the slow flow's exponent); both;
        floquet: the period-1 orbit by shooting and its Floquet multipliers (fl_* variables),
        each point of a line along the last axis started from its neighbour's orbit;
        strobe: full, and the state once per forcing period after a transient (st_<state>_<k>), the
        stroboscopic bifurcation diagram over one axis.
    variant, slow_flow
        The slow flow: a built-in's `variant`, or anything `load_slow_flow` takes (default: the
        system's own, the `problem` of a system file).
    out : path, optional
        A .nc file: points are journaled beside it (an interrupted map resumes), and the NetCDF,
        CSV and .meta.json files are written.
    threads, scheduler
        All cores by default; `scheduler` (tcp://HOST:PORT or local:N) runs on Dask.
    progress : bool
        A progress line on stderr.
    replace_stale : bool
        A journal at `out` from a different sweep is kept as `<out>.journal.stale` and the map starts
        afresh (for a job that owns its folder); by default it is refused.
    fresh : bool
        Discard the finished points of an earlier run at `out` (after every check) and start afresh.
    rh_rtol : float, optional
        The slow-flow method's Routh-Hurwitz tolerance (a setting; default RH_RTOL).
    **settings
        The settings of the method's parts (`map_methods()[name].settings`, each a frozen dataclass
        whose fields carry default, unit, bounds and help): for full and slowflow t_end, transient,
        rtol, atol, qr_interval, blocks, max_norm, max_steps and the early stops stop_min_blocks,
        stop_k, stop_delta, stop_orbit (MAP_DEFAULTS: the Lyapunov defaults, but for the early
        stops), slowflow adds rh_rtol and fp_starts; floquet FLOQUET_MAP_DEFAULTS; strobe adds
        strobe_transient and strobe_periods (in forcing periods). A name no part takes is refused.

    Returns
    -------
    xarray.Dataset
        Dimensions: the axes, in order, then a vector's own (keys.VECTORS). Variables:
        full_class, full_lambda1 (per unit of the model's time), full_track(error), ...,
        sf_class, sf_fp(sf_state), sf_a(power), sf_hurwitz(order), ...; `attrs` hold the
        settings, versions and kernels. The same content as the NetCDF file.

    Examples
    --------
    >>> import robochaos
    >>> ds = robochaos.chaos_map("examples/lorenz.py", {"rho": [20, 28]}, start="off_origin",
    ...                          t_end=300.0, transient=50.0)
    >>> ds.full_lambda1.dims
    ('rho',)
    """
    job = sweep(
        system,
        axes,
        params,
        method=method,
        variant=variant,
        slow_flow=slow_flow,
        start=start,
        rh_rtol=rh_rtol,
        **settings,
    )
    return run_sweep(
        job,
        out,
        threads=threads,
        scheduler=scheduler,
        progress=progress,
        replace_stale=replace_stale,
        fresh=fresh,
        command=command,
    )


def run_sweep(
    job: Sweep,
    out: str | Path | None = None,
    *,
    threads: int | None = None,
    scheduler: str | None = None,
    progress: bool = False,
    replace_stale: bool = False,
    fresh: bool = False,
    command: str = "robochaos.chaos_map",
) -> xarray.Dataset:
    """Run a Sweep built by `sweep` (what `chaos_map` does after building it): the same arguments
    and the same Dataset."""
    return run(
        job,
        out,
        backend=make_backend(threads, scheduler),
        progress=progress,
        replace_stale=replace_stale,
        fresh=fresh,
        command=command,
    )


__all__ = [
    "available_cores",
    "preview",
    "METHOD_ALIASES",
    "CLASSES",
    "ContinuationSettings",
    "IntegrationSettings",
    "LyapunovSettings",
    "OrbitSettings",
    "RobochaosError",
    "CENSUS_DEFAULTS",
    "Attractor",
    "Census",
    "CensusSettings",
    "attractors",
    "attractors_along",
    "AttractorSweep",
    "Basins",
    "basins",
    "__version__",
    "builtin_variants",
    "method_parts",
    "parse_assignment",
    "FLOQUET_CLASSES",
    "FLOQUET_MAP_DEFAULTS",
    "LYAPUNOV_DEFAULTS",
    "MAP_DEFAULTS",
    "N_STARTS",
    "ORBIT_DEFAULTS",
    "RH_RTOL",
    "STATUSES",
    "Branch",
    "Event",
    "FixedPoint",
    "LyapunovResult",
    "Model",
    "PeriodicOrbit",
    "Progress",
    "Trajectory",
    "bifurcation_diagram",
    "builtin_systems",
    "chaos_map",
    "coefficients",
    "continuation",
    "fixed_points",
    "flatten",
    "grid",
    "keys",
    "load",
    "load_slow_flow",
    "lyapunov",
    "map_methods",
    "register_method",
    "slow_start",
    "slowflow_decision",
    "orbit",
    "orbits",
    "run_sweep",
    "sweep",
    "trajectory",
]
