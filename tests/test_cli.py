"""The command line: results as text and JSON, and bad input refused with a named value."""

import json
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT, SYSTEMS

from robochaos.cli import main

SHORT = ["--t-end", "300", "--transient", "50"]


def run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_json_result_is_consistent(capsys):
    code, out, _ = run(
        capsys, "lyap", "--controller", "pd", "--Kp", "54", "--Kv", "1", "--omega", "2", *SHORT, "--json"
    )
    res = json.loads(out)
    assert code == 0 and res["status"] == "ok" and len(res["exponents"]) == 4
    assert res["settings"]["parameters"]["Kp"] == 54 and res["settings"]["parameters"]["Omega"] == 2
    assert res["exponents_per_second"][0] == pytest.approx(2 * res["exponents"][0])  # tau = Omega t
    assert sum(res["exponents"]) == pytest.approx(res["divergence_mean"], rel=1e-2, abs=1e-3)
    assert set(res["tracking_error"]) == {"theta1", "theta2"}


def test_text_output_labels_units(capsys):
    code, out, _ = run(capsys, "lyap", "--controller", "model", "--e", "-0.3", *SHORT, "--start", "desired")
    assert code == 0
    assert "per unit tau" in out and "per second" in out and "tracking error" in out
    assert "first block" in out and "last block" in out


def test_user_system_with_param(capsys):
    code, out, _ = run(
        capsys,
        "lyap",
        "--system",
        str(ROOT / "examples" / "lorenz.py"),
        "--param",
        "rho=28",
        "--start",
        "1,1,1",
        "--t-end",
        "200",
        "--transient",
        "20",
        "--json",
    )
    res = json.loads(out)
    assert code == 0 and len(res["exponents"]) == 3 and res["exponents"][0] > 0.5


@pytest.mark.parametrize(
    "args, message",
    [
        (["--omega", "0"], "`Omega` must be greater than 0"),
        (["--omega", "-2"], "`Omega` must be greater than 0"),
        (["--controller", "model", "--e", "-1"], "`e` must be greater than -1 (masses cannot be negative), got -1"),
        (["--controller", "model", "--e", "-1.5"], "got -1.5"),
        (["--controller", "pd", "--e", "0.1"], "unknown parameter 'e' for system `pd`"),
        (["--param", "mass=3"], "unknown parameter 'mass'"),
        (["--param", "m1=-2"], "`m1` must be greater than 0 (a mass, length or inertia must be positive)"),
        (["--start", "1,2"], "a starting state needs 4 finite numbers"),
        (["--start", "sideways"], "start must be one of rest, desired"),
        (["--t-end", "100"], "`t_end` must be greater than `transient`"),
        (["--system", str(SYSTEMS / "no_system.py")], "must define `system = System(...)`"),
        (["--system", str(SYSTEMS / "missing.py")], "does not exist"),
    ],
)
def test_bad_input_is_refused_with_the_value_named(capsys, args, message):
    code, out, err = run(capsys, "lyap", *args)
    assert code == 2 and out == ""
    assert message in err


def test_non_number_is_refused_by_the_installed_command():
    proc = subprocess.run(
        [sys.executable, "-m", "robochaos.cli", "lyap", "--Kp", "abc"], capture_output=True, text=True
    )
    assert proc.returncode == 2 and "must be a number, got 'abc'" in proc.stderr


def test_coefficients_agree_with_linear_algebra(capsys, pd):
    """omega_k, E_f and F from `robochaos coefficients` against numpy on the full equations."""
    import numpy as np

    code, out, _ = run(
        capsys, "coefficients", "--controller", "pd", "--Kp", "54", "--Kv", "1", "--omega", "2", "--json"
    )
    v = json.loads(out)["values"]
    assert code == 0
    c = pd.constants({"Kp": 54.0, "Kv": 0.0, "Omega": 2.0, "Af1": 0.0, "Af2": 0.0})
    jac = pd.kernels.jacobian(0.0, np.zeros(4), c)  # [[0, I], [-M0^-1 K0, 0]] at rest, undamped
    A = -jac[2:, :2]  # M0^-1 K0
    w2 = np.sort(np.linalg.eigvals(A).real)[::-1]
    assert [v["omega1"], v["omega2"]] == pytest.approx(np.sqrt(w2), rel=1e-12)
    M0 = np.array(
        [[v["P1"] + 1 + v["P2"] + 2 * v["P2"] * v["P3"], 1 + v["P2"] * v["P3"]], [1 + v["P2"] * v["P3"], 1.0]]
    )
    K0 = v["Kpn"] * np.eye(2)
    assert v["E_f"] == pytest.approx(np.linalg.det(K0 - M0), rel=1e-12)
    F = np.linalg.solve(K0 - M0, [v["Af1"], v["Af2"]])  # forced response per unit (i E1 + E2)
    assert [v["F1"], v["F2"]] == pytest.approx(F, rel=1e-12)
    assert v["sigma1"] == pytest.approx((3 - v["omega1"]) / 3, rel=1e-12)  # eq. 22: 3 = omega1 + 3 sigma1


def test_slowflow_command_integrates_and_refuses_bad_input(capsys, tmp_path):
    code, out, _ = run(
        capsys,
        "slowflow",
        "--controller",
        "pd",
        "--variant",
        "consistent",
        "--samples",
        "3",
        "--t-end",
        "10",
        "--json",
        "--plot",
        str(tmp_path / "sf.png"),
    )
    res = json.loads(out)
    assert code == 0 and res["status"] == "ok" and len(res["y"]) == 3 and res["y"][0] == [0.01] * 4
    assert (tmp_path / "sf.png").read_bytes()[:4] == b"\x89PNG"
    code, _, err = run(capsys, "slowflow", "--controller", "pd", "--start", "1,2")
    assert code == 2 and "needs 4 finite numbers" in err


def test_fixedpoints_command_reports_verdicts(capsys):
    code, out, _ = run(capsys, "fixedpoints", "--controller", "pd", "--Kp", "54", "--Kv", "4", "--omega", "2", "--json")
    res = json.loads(out)
    assert code == 0 and res["count"] == len(res["fixed_points"]) >= 1
    for fp in res["fixed_points"]:
        assert fp["a"][0] == pytest.approx(1.0)
        stable = max(re for re, _ in fp["eigenvalues"]) < 0
        assert (fp["verdict"] == "asymptotically stable") == stable
    code, _, err = run(capsys, "fixedpoints", "--rh-rtol", "-1")
    assert code == 2 and "tolerance must be >= 0" in err


def test_fixedpoints_command_gives_the_maps_decision(capsys):
    """At (54, 1), Omega = 2 the smallest fixed point is unstable, so the slow flow's exponent decides."""
    code, out, _ = run(capsys, "fixedpoints", "--controller", "pd", "--Kp", "54", "--Kv", "1", "--omega", "2", "--json")
    res = json.loads(out)
    smallest = res["fixed_points"][0]
    assert code == 0 and max(re for re, _ in smallest["eigenvalues"]) > 0
    lam, err = res["slowflow_lambda1"], res["slowflow_stderr"]
    assert lam + 3 * err < 0 and res["map_verdict"] == "stable_lyapunov"


def test_user_slow_flow_of_three_degrees_of_freedom(capsys):
    """`--system FILE` on the slow-flow commands derives the file's `problem` (cached): the chain's
    frequencies against numpy's eigenvalues, and its one fixed point's verdict against its eigenvalues."""
    import numpy as np

    chain = str(ROOT / "examples" / "chain3.py")
    code, out, _ = run(capsys, "coefficients", "--system", chain, "--param", "k=2", "--json")
    v = json.loads(out)["values"]
    K = 2 * np.array([[2.0, -1, 0], [-1, 2, -1], [0, -1, 2]])
    assert code == 0 and [v[f"omega{k}"] for k in (1, 2, 3)] == pytest.approx(
        np.sqrt(np.sort(np.linalg.eigvalsh(K))[::-1]), rel=1e-12
    )
    code, out, _ = run(capsys, "fixedpoints", "--system", chain, "--param", "F=0.05", "--starts", "50", "--json")
    res = json.loads(out)
    assert code == 0 and res["count"] >= 1
    for fp in res["fixed_points"]:
        assert len(fp["a"]) == 7 and len(fp["hurwitz"]) == 4 and len(fp["state"]) == 6
        assert (max(re for re, _ in fp["eigenvalues"]) < 0) == (res["map_verdict"].startswith("stable"))


@pytest.mark.parametrize(
    "args, message",
    [
        (["--system", str(ROOT / "examples" / "lorenz.py")], "must define `problem = MMSProblem(...)`"),
        (["--system", str(SYSTEMS / "missing.py")], "does not exist"),
        (["--system", str(ROOT / "examples" / "chain3.py"), "--controller", "pd"], "not both"),
    ],
)
def test_bad_user_slow_flows_are_refused(capsys, args, message):
    code, out, err = run(capsys, "coefficients", *args)
    assert code == 2 and out == "" and message in err


def test_slowflow_plot_draws_smooth_labelled_curves_and_the_table_says_where_it_aliases(tmp_path, monkeypatch, capsys):
    """`slowflow --plot` draws PLOT_SAMPLES points per state however few --samples it prints, each
    state on its own labelled axis (the trajectory plot); the table says when its rows are too
    far apart for the oscillation (their spacing against twice the mean time between the dense
    run's turning points), and the --samples it names resolves it: then no note."""
    import robochaos
    from robochaos import cli
    from robochaos.runtime import plots

    drawn = []
    real = plots.DRAWERS["trajectory"]
    monkeypatch.setitem(plots.DRAWERS, "trajectory", lambda ds, **kw: drawn.append(real(ds, **kw)) or drawn[-1])
    out = tmp_path / "sf.png"
    assert main(["slowflow", "--controller", "pd", "--t-end", "50", "--samples", "5", "--plot", str(out)]) == 0
    text = capsys.readouterr().out
    series = drawn[0].axes[:4]
    assert [len(ax.lines[0].get_xdata()) for ax in series] == [cli.PLOT_SAMPLES] * 4
    assert [ax.get_ylabel() for ax in series] == ["x1", "y1", "x2", "y2"] and series[-1].get_xlabel() == "tau"
    note = text.strip().splitlines()[-1]
    assert "alias it; --samples" in note and out.stat().st_size > 0
    needed = int(note.split("--samples ")[1].split()[0])
    dense = robochaos.trajectory(robochaos.load_slow_flow("pd"), np.linspace(0, 50, 20001), start="small")
    period = cli.shortest_swing(dense.t, dense.y)
    assert 50 / (needed - 1) < period / 2  # the rows it asks for are closer than half the period
    assert main(["slowflow", "--controller", "pd", "--t-end", "50", "--samples", str(needed)]) == 0
    assert "alias" not in capsys.readouterr().out


@pytest.mark.parametrize(
    ("command", "form"), [("continue", "FROM:TO"), ("diagram", "FROM:TO:COUNT"), ("attractors", "FROM:TO:COUNT")]
)
def test_each_command_s_help_gives_the_range_form_it_takes(capsys, command, form):
    """`diagram --help` offered continue's NAME=FROM:TO, which the diagram refuses (it sweeps
    FROM:TO:COUNT): each command's --param now names its own form."""
    with pytest.raises(SystemExit):
        main([command, "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert f"--param NAME=VALUE|NAME={form} " in text and (form == "FROM:TO:COUNT") == ("FROM:TO:COUNT" in text)


@pytest.mark.parametrize(
    "argv, axes, fixed",
    [
        (["--omega", "2"], {"Kp": "0:100:51", "Kv": "0:20:21"}, {"Omega": "2"}),  # one value: fixed, the paper's grid
        (["--kp", "54", "--omega", "2"], {"Kv": "0:20:21"}, {"Kp": "54", "Omega": "2"}),
        (["--kp", "40:60:3", "--kv", "2"], {"Kp": "40:60:3"}, {"Kv": "2"}),
        (["--omega", "1,2", "--param", "m2=9"], {"Omega": "1,2"}, {"m2": "9"}),
        (["--kp", "54", "--kv", "1"], {"Kp": "54", "Kv": "1"}, {}),  # both gains fixed: the one point
    ],
)
def test_a_robots_spelling_with_one_value_fixes_the_parameter(argv, axes, fixed):
    """`map --method floquet --omega 2` maps the gains at Omega = 2 (it mapped one point)."""
    from robochaos.cli import _map_axes, parser

    args = parser().parse_args(["map", *argv])
    got_axes, got_fixed = _map_axes(args, builtin=True)
    assert dict(got_axes) == axes and {k: float(v) for k, v in got_fixed.items()} == {
        k: float(v) for k, v in fixed.items()
    }
