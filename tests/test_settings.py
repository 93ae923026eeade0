"""Settings defined once (issue 24): every setting's default is written in its settings class only;
the library (runtime/, robochaos/) never types it again, the command line shows it from there, and
the API's tables of defaults are the classes' own."""

import ast
from dataclasses import fields
from pathlib import Path

import pytest

import robochaos
from robochaos.runtime import methods
from robochaos.runtime.methods.exponent import MapLyapunovSettings
from robochaos.runtime.methods.floquet import FloquetMapSettings
from robochaos.runtime.settings import Settings, with_defaults

ROOT = Path(__file__).resolve().parents[1]
LIBRARY = [*(ROOT / "runtime").rglob("*.py"), *(ROOT / "robochaos").glob("*.py")]
CLASSES = {
    robochaos.IntegrationSettings,
    robochaos.LyapunovSettings,
    robochaos.OrbitSettings,
    robochaos.ContinuationSettings,
    *(m.settings for m in methods.METHODS.values()),
}
DEFINITIONS = {"setting", "with_defaults"}  # the calls that declare a default


def _literal(node):
    try:
        value = ast.literal_eval(node)
    except (ValueError, TypeError, SyntaxError, MemoryError, RecursionError):
        return None
    return value if isinstance(value, (int, float)) and not isinstance(value, bool) else None


def _typed(path: Path):
    """(setting name, literal value, line) for every literal bound to a name in `path`: a parameter
    default, a keyword argument, a dict entry, an argparse option's default (by its dest)."""
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            args = node.args
            positional = args.posonlyargs + args.args
            for a, d in zip(positional[len(positional) - len(args.defaults) :], args.defaults):
                yield a.arg, _literal(d), d.lineno
            for a, d in zip(args.kwonlyargs, args.kw_defaults):
                if d is not None:
                    yield a.arg, _literal(d), d.lineno
        elif isinstance(node, ast.Call):
            callee = getattr(node.func, "id", getattr(node.func, "attr", ""))
            owner = getattr(getattr(node.func, "value", None), "id", "")
            if callee in DEFINITIONS or owner == "np":  # a definition, or numpy's own keywords
                continue
            keywords = {k.arg: k.value for k in node.keywords if k.arg}
            for name, value in keywords.items():
                yield name, _literal(value), value.lineno
            if callee == "add_argument" and "default" in keywords and node.args:
                flag = next((a.value for a in node.args if isinstance(a, ast.Constant)), "")
                dest = getattr(keywords.get("dest"), "value", flag.lstrip("-").replace("-", "_"))
                yield dest, _literal(keywords["default"]), node.lineno
        elif isinstance(node, ast.Dict):
            for k, v in zip(node.keys, node.values):
                if isinstance(k, ast.Constant) and isinstance(k.value, str):
                    yield k.value, _literal(v), v.lineno


def test_no_default_is_typed_twice_in_the_library():
    defaults = {(o.name, o.default) for cls in CLASSES for o in cls.options()}
    twice = [
        f"{path.relative_to(ROOT)}:{line}: {name} = {value!r}"
        for path in LIBRARY
        for name, value, line in _typed(path)
        if value is not None and (name, value) in defaults
    ]
    assert not twice, "defaults typed again (read them from their settings class):\n" + "\n".join(twice)


def test_the_check_finds_a_default_typed_again(tmp_path):
    """The test above can fail: a module typing rtol=1e-6 (the integrator's default) is caught."""
    bad = tmp_path / "bad.py"
    bad.write_text("def run(x, rtol=1e-06):\n    return x\n\nOPTS = {'blocks': 10}\n")
    found = {(n, v) for n, v, _ in _typed(bad)}
    assert ("rtol", 1e-06) in found and ("blocks", 10) in found


def test_the_apis_tables_are_the_classes_defaults():
    assert robochaos.LYAPUNOV_DEFAULTS == robochaos.LyapunovSettings.defaults()
    assert robochaos.MAP_DEFAULTS == MapLyapunovSettings.defaults()
    assert robochaos.ORBIT_DEFAULTS == robochaos.OrbitSettings.defaults()
    assert robochaos.FLOQUET_MAP_DEFAULTS == FloquetMapSettings.defaults()


def test_with_defaults_keeps_help_bounds_and_checks():
    Fast = with_defaults(robochaos.LyapunovSettings, "Fast", "shorter runs", t_end=300.0)
    assert Fast().t_end == 300.0 and Fast.__dataclass_params__.frozen
    base = {f.name: f.metadata for f in fields(robochaos.LyapunovSettings)}
    assert all(f.metadata == base[f.name] for f in fields(Fast))
    with pytest.raises(robochaos.RobochaosError, match="`t_end` must be greater than `transient`"):
        Fast(transient=400.0)
    with pytest.raises(TypeError, match="no field nope"):
        with_defaults(robochaos.LyapunovSettings, "Bad", "", nope=1)
    assert issubclass(Fast, Settings)
