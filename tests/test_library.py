"""robochaos as a library: maps of any system over any of its parameters, the Python API against the
command line, the robots through the generic path, CF files, and a runtime that needs no sympy."""

import ast
import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from conftest import ROOT

import robochaos
from robochaos.cli import main

LORENZ = str(ROOT / "examples" / "lorenz.py")
ROBOT3R = str(ROOT / "examples" / "robot3r.py")
CHAIN = str(ROOT / "examples" / "chain3.py")
SHORT = ["--t-end", "300", "--transient", "50"]
QUIET = ["--quiet", "--threads", "2"]


def _map(tmp_path, name, *argv):
    out = tmp_path / f"{name}.nc"
    assert main(["map", *QUIET, *argv, "--out", str(out)]) == 0
    return xr.open_dataset(out, engine="scipy"), out


def _lyap(capsys, *argv):
    capsys.readouterr()
    assert main(["lyap", *argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_lorenz_map_over_rho_and_sigma_equals_lyap_at_its_points(tmp_path, capsys):
    ds, _ = _map(
        tmp_path,
        "lorenz",
        "--system",
        LORENZ,
        "--axis",
        "rho=20:28:2",
        "--axis",
        "sigma=8,10",
        "--start",
        "off_origin",
        "--stop-min-blocks",
        "0",
        *SHORT,
    )  # the whole window, as lyap
    assert ds.full_lambda1.dims == ("rho", "sigma") and ds.attrs["system"] == "lorenz"
    for rho in (20.0, 28.0):
        for sigma in (8.0, 10.0):
            res = _lyap(
                capsys,
                "--system",
                LORENZ,
                "--param",
                f"rho={rho}",
                "--param",
                f"sigma={sigma}",
                "--start",
                "off_origin",
                "--exponents",
                "1",
                *SHORT,
            )  # one set of defaults
            assert ds.full_lambda1.sel(rho=rho, sigma=sigma).item() == res["exponents"][0]
    assert ds.full_lambda1.sel(rho=28.0, sigma=10.0).item() == pytest.approx(0.906, abs=0.1)  # Sprott, table A.1
    assert ds.full_class.sel(rho=28.0, sigma=10.0).item() == robochaos.CLASSES.index("chaotic")


def test_the_robot_map_through_axis_equals_the_one_through_kp_kv(tmp_path):
    """Spellings go in the paper's order (Omega, e, Kp, Kv), then each --axis as given."""
    common = ["--controller", "model", "--method", "both", *SHORT]
    a, _ = _map(tmp_path, "spelled", *common, "--e", "-0.9:-0.6:2", "--kp", "30,50", "--kv", "1,4")
    b, _ = _map(tmp_path, "axes", *common, "--axis", "e=-0.9,-0.6", "--axis", "Kp=30:50:2", "--axis", "Kv=1,4")
    c, _ = _map(tmp_path, "mixed", *common, "--Kp", "30,50", "--axis", "Kv=1:4:2", "--axis", "e=-0.9,-0.6")
    assert a.full_lambda1.dims == b.full_lambda1.dims == ("e", "Kp", "Kv") and a.e.values.tolist() == [-0.9, -0.6]
    assert c.full_lambda1.dims == ("Kp", "Kv", "e")
    assert set(a.data_vars) == set(b.data_vars) == set(c.data_vars)
    for k in a.data_vars:
        assert np.array_equal(a[k].values, b[k].values, equal_nan=True), k
        assert np.array_equal(a[k].values, c[k].transpose(*a[k].dims).values, equal_nan=True), k


def test_the_python_api_map_equals_the_command_line_map(tmp_path):
    cli, _ = _map(tmp_path, "cli", "--controller", "pd", "--kp", "40,54", "--kv", "1,4", *SHORT)
    api = robochaos.chaos_map(
        "pd", {"Kp": [40, 54], "Kv": "1,4"}, method="both", threads=2, t_end=300.0, transient=50.0
    )
    assert api.sizes == cli.sizes and json.loads(api.attrs["parameters"])["Omega"] == 2.0  # at its default
    for k in cli.data_vars:
        assert np.array_equal(cli[k].values, api[k].values, equal_nan=True), k
    assert json.loads(api.attrs["settings"]) == json.loads(cli.attrs["settings"])


def test_a_planar_3r_robot_maps_over_its_gains(tmp_path, capsys):
    ds, out = _map(
        tmp_path,
        "robot3r",
        "--system",
        ROBOT3R,
        "--axis",
        "Kp=40,60",
        "--axis",
        "Kv=1,4",
        "--stop-min-blocks",
        "0",
        *SHORT,
    )
    assert ds.full_track.dims == ("Kp", "Kv", "error")
    assert list(ds.error.values) == [f"theta{i}" for i in (1, 2, 3)]
    res = _lyap(capsys, "--system", ROBOT3R, "--Kp", "60", "--Kv", "1", "--exponents", "1", *SHORT)
    assert ds.full_lambda1.sel(Kp=60.0, Kv=1.0).item() == res["exponents"][0]
    assert ds.full_track.sel(Kp=60.0, Kv=1.0, error="theta3").item() == res["tracking_error"]["theta3"]
    rows = list(csv.DictReader(open(out.with_suffix(".csv"))))
    assert [list(r)[:2] for r in rows[:1]] == [["Kp", "Kv"]] and len(rows) == 4


def test_the_slow_flow_rule_works_for_a_slow_flow_of_six_states(tmp_path):
    """The three-mass chain: fixed points, Routh-Hurwitz with a6..a0 and Delta_2..Delta_5, each
    recorded verdict against the eigenvalues of the recorded fixed point."""
    ds = robochaos.chaos_map(
        CHAIN, {"F": [0.05, 0.5], "c": [0.05, 0.2]}, method="slowflow", threads=2, t_end=300.0, transient=50.0
    )
    slow = robochaos.load_slow_flow(CHAIN)
    assert slow.n == 6
    assert sorted(ds.power.values) == list(range(7)) and list(ds.order.values) == [2, 3, 4, 5]
    assert (ds.sf_a.sel(power=6).values == 1.0).all() and "sf_h1" in ds
    for F in ds.F.values:
        for c in ds.c.values:
            p = ds.sel(F=F, c=c)
            y = p.sf_fp.sel(sf_state=list(slow.state_labels)).values
            consts = slow.constants({"F": F, "c": c})
            assert np.abs(slow.kernels.rhs(0.0, y, consts)).max() < 1e-8
            J = slow.kernels.jacobian(0.0, y, consts)
            assert p.sf_a.sel(power=list(range(6, -1, -1))).values == pytest.approx(np.poly(J), rel=1e-9, abs=1e-12)
            growth = np.linalg.eigvals(J).real.max()
            by_rh = p.sf_class.item() == robochaos.CLASSES.index("stable_routh_hurwitz")
            assert (growth < 0) if by_rh else np.isfinite(p.sf_lambda1.item())  # else the exponent decided
            if growth > 0:
                assert not by_rh


def test_files_follow_cf(tmp_path):
    ds, out = _map(
        tmp_path,
        "cf",
        "--controller",
        "pd",
        "--kp",
        "40,54",
        "--kv",
        "1",
        "--param",
        "Omega=1.5",
        "--method",
        "full",
        *SHORT,
    )
    for name in [*ds.coords, *ds.data_vars]:
        assert ds[name].attrs.get("units"), name
    assert (ds.Kp.units, ds.Kv.units, ds.Omega.units) == ("N m/rad", "N m s/rad", "rad/s")
    assert ds.full_lambda1.units == "1" and ds.attrs["time"] == "tau"  # per unit of tau: UDUNITS has no tau
    assert ds.full_lambda1.long_name.endswith(", per unit of tau")
    assert ds.Omega.dims == () and ds.Omega.item() == 1.5  # a fixed value: a scalar coordinate, no dimension
    assert ds.attrs["Conventions"].startswith("CF-")
    history = ds.attrs["history"]
    meta = json.loads(out.with_suffix(".meta.json").read_text())
    assert robochaos.__version__ in history and meta["kernels"]["pd"][:16] in history and "robochaos map" in history
    model = robochaos.load("model")
    assert model.parameter("Kp")["units"] == "s-2"  # computed torque's gain is an acceleration command


def test_a_system_built_in_the_session_needs_no_file(capsys):
    import sympy as sp

    from robochaos import Parameter, System

    x, y, z, t = sp.symbols("x y z t", real=True)
    sigma, rho, beta = sp.symbols("sigma rho beta", real=True)
    system = System(
        name="lorenz_here",
        time=t,
        states=(x, y, z),
        parameters=(Parameter(sigma, 10.0), Parameter(rho, 28.0), Parameter(beta, 8 / 3)),
        rhs=(sigma * (y - x), x * (rho - z) - y, x * y - beta * z),
    )
    here = robochaos.lyapunov(system, {"rho": 28.0}, [1, 1, 1], t_end=200.0, transient=20.0)
    filed = _lyap(
        capsys,
        "--system",
        LORENZ,
        "--param",
        "beta=2.6666666666666665",
        "--start",
        "1,1,1",
        "--t-end",
        "200",
        "--transient",
        "20",
    )
    assert here.exponents == filed["exponents"]
    traj = robochaos.trajectory(system, np.linspace(0, 1, 11), start=[1, 1, 1])
    assert traj.status == "ok" and traj.y.shape == (11, 3) and traj.y[0].tolist() == [1, 1, 1]


def test_a_trajectory_from_the_compiled_integrator_matches_a_closed_form():
    """Lorenz with sigma = 1 and x = y on the z = 0 plane ... is not closed-form; the origin's linear
    flow is: dz/dt = -beta z from (0, 0, 1) gives z = e^(-beta t)."""
    times = np.linspace(0.0, 2.0, 9)
    traj = robochaos.trajectory(LORENZ, times, {"beta": 2.0}, start=[0, 0, 1], rtol=1e-11, atol=1e-13)
    assert traj.y[:, 2] == pytest.approx(np.exp(-2.0 * times), rel=1e-8)
    assert np.all(traj.y[:, :2] == 0)


def test_version_is_printed(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0 and capsys.readouterr().out.strip() == f"robochaos {robochaos.__version__}"


def test_importing_the_runtime_and_running_a_spectrum_loads_no_sympy():
    """A spectrum loads neither sympy, jinja2 nor derive/; a map adds xarray (which itself imports
    dask, and so jinja2, where dask is installed) but still no sympy and no derive/."""
    symbolic = ("sympy", "symengine", "robochaos.derive", "robochaos.study", "robochaos.runtime.distributed")
    code = (
        "import sys, robochaos; r = robochaos.lyapunov('pd', t_end=120.0, transient=20.0); "
        f"bad = lambda extra: sorted(m for m in sys.modules if m.startswith({symbolic!r} + extra)); "
        "print(r.status, bad(('jinja2',))); "
        "ds = robochaos.chaos_map('pd', {'Kp': [54]}, t_end=120.0, transient=20.0); print(bad(()))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip().splitlines()[-2:] == ["ok []", "[]"]


PACKAGES = {
    "base": "base",
    "derive": "derive",
    "runtime": "runtime",
    "study": "study",
    "audit": "audit",
    "templates": "templates",
    "generated": "generated",
    "robochaos": "robochaos",
}
# what each layer may import (module-level and lazy imports alike): data flows one way
ALLOWED = {
    "base": {"base"},
    "derive": {"base", "derive"},
    "runtime": {"base", "runtime"},
    "robochaos": {"robochaos", "base", "runtime", "derive", "study", "audit"},
    "study": {"study", "robochaos", "audit"},
    "audit": {"audit", "base", "derive", "runtime", "robochaos"},
}


def _imports(path: Path, package: str) -> set:
    """The robochaos layers a module imports, from its source."""
    tree = ast.parse(path.read_text())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(parts + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            names = [target + "." + a.name for a in node.names] if target == "robochaos" else [target]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            continue
        for name in names:
            parts = name.split(".")
            if parts[0] == "robochaos":
                found.add(
                    parts[1] if len(parts) > 1 and parts[1] in PACKAGES and parts[1] != "robochaos" else "robochaos"
                )
    return found


def test_layers_import_one_way_and_the_study_uses_only_the_public_api():
    for layer, allowed in ALLOWED.items():
        folder = ROOT / PACKAGES[layer]
        package = "robochaos" if layer == "robochaos" else f"robochaos.{layer}"
        for path in folder.rglob("*.py"):
            rel = path.relative_to(folder).with_suffix("")
            mod = ".".join([package, *rel.parts]).removesuffix(".__init__")
            pkg = mod if path.name == "__init__.py" else mod.rsplit(".", 1)[0]
            bad = _imports(path, pkg) - allowed
            assert not bad, f"{path.relative_to(ROOT)} imports {bad}"
    for path in (ROOT / "study").glob("*.py"):
        text = path.read_text()
        assert "robochaos.runtime" not in text and "from ..runtime" not in text, path
    # the library never imports the study or the audit (the audit's slow-flow variant is an entry
    # point), and the audit's command does not go through the CLI
    for name in ("api.py", "__init__.py"):
        assert not _imports(ROOT / "robochaos" / name, "robochaos") & {"audit", "study"}, name
    assert "robochaos.cli" not in (ROOT / "audit" / "__main__.py").read_text()


def _module_files() -> dict:
    """robochaos module name -> its source file, over every package folder."""
    out = {}
    for layer, folder in PACKAGES.items():
        package = "robochaos" if layer == "robochaos" else f"robochaos.{layer}"
        for path in (ROOT / folder).rglob("*.py"):
            parts = path.relative_to(ROOT / folder).with_suffix("").parts
            name = ".".join([package, *parts]).removesuffix(".__init__")
            out[name] = path
    return out


def _top_level_imports(name: str, path: Path, modules: dict) -> set:
    """The robochaos modules `name` imports when it is imported (module-level statements only)."""
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found = set()
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.ImportFrom):
            base = package.split(".")[: len(package.split(".")) - node.level + 1] if node.level else []
            target = ".".join(base + ([node.module] if node.module else []))
            candidates = [f"{target}.{a.name}" for a in node.names] + [target]
        elif isinstance(node, ast.Import):
            candidates = [a.name for a in node.names]
        else:
            continue
        found |= {c for c in candidates if c in modules and c != name}
    return found


def test_the_package_links_match_the_installed_layout():
    """robochaos/<layer> links to the top-level folder that package-dir installs as
    robochaos.<layer>, so that mypy and editors resolve the imports the install does."""
    import tomllib

    dirs = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-dir"]
    for package, folder in dirs.items():
        link = ROOT / "robochaos" / package.split(".", 1)[1]
        assert link.is_symlink() and link.resolve() == (ROOT / folder).resolve(), package
    assert sorted(p.name for p in (ROOT / "robochaos").iterdir() if p.is_symlink()) == sorted(
        p.split(".", 1)[1] for p in dirs
    )


def test_every_package_folder_is_listed_for_the_install():
    """Each folder with an __init__.py under a package-dir (runtime/plots, runtime/preview, ...) is
    in pyproject's packages: a wheel or a non-editable install holds only the listed ones."""
    import tomllib

    tool = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    found = {"robochaos"}
    for package, folder in tool["package-dir"].items():
        for init in (ROOT / folder).rglob("__init__.py"):
            if "__pycache__" not in init.parts:
                found.add(".".join([package, *init.parent.relative_to(ROOT / folder).parts]))
    assert sorted(found) == sorted(tool["packages"])


def test_no_module_imports_itself_through_a_cycle():
    modules = _module_files()
    graph = {name: _top_level_imports(name, path, modules) for name, path in modules.items()}
    state = {}

    def visit(node, stack):
        state[node] = "open"
        for nxt in graph[node]:
            if state.get(nxt) == "open":
                raise AssertionError("import cycle: " + " -> ".join(stack[stack.index(nxt) :] + [nxt]))
            if nxt not in state:
                visit(nxt, stack + [nxt])
        state[node] = "done"

    for name in sorted(graph):
        if name not in state:
            visit(name, [name])
    assert graph["robochaos.runtime.distributed"] >= {"robochaos.runtime.sweep"}  # the check sees real edges


def test_test_modules_share_code_through_references_not_each_other():
    """A test module imports helpers from tests/references.py or conftest.py, never from another
    test module (whose import would run its module-level fixtures and couple their edits)."""
    import ast

    tests = Path(__file__).resolve().parent
    own = {p.stem for p in tests.glob("test_*.py")}
    for path in tests.glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            names = (
                [a.name for a in node.names]
                if isinstance(node, ast.Import)
                else [node.module]
                if isinstance(node, ast.ImportFrom) and node.module
                else []
            )
            assert not own & {n.split(".")[0] for n in names}, f"{path.name} imports a test module: {names}"


def test_every_status_is_in_the_one_table_for_its_kind():
    """The statuses written in runtime/ (status="...", .status = "...") are runtime/status.py's, for
    the kind of result that carries them; a map point's, an orbit's and the engine's codes come from it."""
    from robochaos.runtime import methods, orbit, status

    assert methods.STATUSES == status.of(status.POINT) == ("ok", "unbounded", "not_converged", "failed")
    assert orbit.STATUSES == status.of(status.ORBIT)
    assert [name for _, (name, _) in sorted(status.CODES.items())] == list(status.of(status.INTEGRATION))
    written = set()
    for path in (ROOT / "runtime").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            targets = []
            if isinstance(node, ast.keyword) and node.arg == "status":
                targets = [node.value]
            elif isinstance(node, ast.Assign) and any(getattr(t, "attr", None) == "status" for t in node.targets):
                targets = [node.value.elts[0] if isinstance(node.value, ast.Tuple) else node.value]
            elif isinstance(node, ast.Assign) and isinstance(node.targets[0], ast.Tuple):
                names = [getattr(t, "attr", None) for t in node.targets[0].elts]
                if "status" in names and isinstance(node.value, ast.Tuple):
                    targets = [node.value.elts[names.index("status")]]
            written |= {t.value for t in targets if isinstance(t, ast.Constant) and isinstance(t.value, str)}
    assert written and written <= set(status.TABLE), written - set(status.TABLE)
