"""robochaos: where feedback-controlled robots stop tracking and turn chaotic.

derive/ (sympy) -> templates/ (Jinja) -> generated/ (committed kernels) -> runtime/ (numerics),
and this package's Python API on top (robochaos/api.py, docs/api.md):

    import robochaos
    res = robochaos.lyapunov("pd", {"Kp": 54, "Kv": 1})
    ds = robochaos.chaos_map("examples/lorenz.py", {"rho": "20:30:6"})

    orb = robochaos.orbit("pd", {"Kp": 54, "Kv": 4})        # shooting, Floquet multipliers
    found = robochaos.attractors("pd", {"Kp": 54, "Kv": 1})  # every attractor, basin fractions
    branches = robochaos.continuation("pd", "Kv", (4, 0.5), {"Kp": 54})

`System`, `Parameter`, `Symmetry` and `MMSProblem` (to describe a system in a session) import sympy, on first use.
"""

from .api import (
    CENSUS_DEFAULTS,
    CLASSES,
    FLOQUET_CLASSES,
    FLOQUET_MAP_DEFAULTS,
    LYAPUNOV_DEFAULTS,
    MAP_DEFAULTS,
    N_STARTS,
    ORBIT_DEFAULTS,
    RH_RTOL,
    STATUSES,
    Attractor,
    AttractorSweep,
    Basins,
    Branch,
    Census,
    CensusSettings,
    ContinuationSettings,
    Curve,
    Event,
    FixedPoint,
    IntegrationSettings,
    LyapunovResult,
    LyapunovSettings,
    Model,
    OrbitSettings,
    PeriodicOrbit,
    Progress,
    RobochaosError,
    Trajectory,
    attractors,
    attractors_along,
    available_cores,
    basins,
    bifurcation_curves,
    bifurcation_diagram,
    builtin_systems,
    chaos_map,
    coefficients,
    continuation,
    draw_curves,
    fixed_points,
    flatten,
    grid,
    keys,
    load,
    load_slow_flow,
    lyapunov,
    map_methods,
    orbit,
    orbit_path,
    orbits,
    output_folder,
    plot,
    poincare_section,
    preview,
    register_method,
    result_dataset,
    run_sweep,
    slowflow_decision,
    sweep,
    thread_count,
    trajectory,
)
from .base.provenance import __version__

_SYMBOLIC = {
    "System": "robochaos.derive.system",
    "Parameter": "robochaos.derive.system",
    "Symmetry": "robochaos.derive.system",
    "MMSProblem": "robochaos.derive.mms.problem",
    "Ordering": "robochaos.derive.mms.problem",
    "Resonance": "robochaos.derive.mms.problem",
}


def __getattr__(name):
    """The symbolic classes, imported (with sympy) only when asked for."""
    if name in _SYMBOLIC:
        from importlib import import_module

        return getattr(import_module(_SYMBOLIC[name]), name)
    raise AttributeError(f"module 'robochaos' has no attribute {name!r}")


__all__ = [
    "__version__",
    "builtin_systems",
    "preview",
    "available_cores",
    "thread_count",
    "load",
    "load_slow_flow",
    "lyapunov",
    "trajectory",
    "poincare_section",
    "coefficients",
    "fixed_points",
    "grid",
    "sweep",
    "run_sweep",
    "flatten",
    "map_methods",
    "register_method",
    "slowflow_decision",
    "chaos_map",
    "orbit",
    "orbits",
    "orbit_path",
    "plot",
    "result_dataset",
    "output_folder",
    "attractors",
    "attractors_along",
    "basins",
    "continuation",
    "bifurcation_curves",
    "draw_curves",
    "bifurcation_diagram",
    "Model",
    "LyapunovResult",
    "FixedPoint",
    "Trajectory",
    "PeriodicOrbit",
    "Branch",
    "Curve",
    "Event",
    "Census",
    "AttractorSweep",
    "Basins",
    "Attractor",
    "Progress",
    "MAP_DEFAULTS",
    "FLOQUET_MAP_DEFAULTS",
    "LYAPUNOV_DEFAULTS",
    "ORBIT_DEFAULTS",
    "CENSUS_DEFAULTS",
    "N_STARTS",
    "RH_RTOL",
    "CLASSES",
    "FLOQUET_CLASSES",
    "STATUSES",
    "keys",
    "IntegrationSettings",
    "LyapunovSettings",
    "OrbitSettings",
    "CensusSettings",
    "ContinuationSettings",
    "RobochaosError",
    *_SYMBOLIC,
]
