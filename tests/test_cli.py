"""The command line: results as text and JSON, and bad input refused with a named value."""
import json
import subprocess
import sys

import pytest

from conftest import ROOT, SYSTEMS
from robochaos.cli import main

SHORT = ["--t-end", "300", "--transient", "50"]


def run(capsys, *args):
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def test_json_result_is_consistent(capsys):
    code, out, _ = run(capsys, "lyap", "--controller", "pd", "--Kp", "54", "--Kv", "1", "--omega", "2",
                       *SHORT, "--json")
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
    code, out, _ = run(capsys, "lyap", "--system", str(ROOT / "examples" / "lorenz.py"), "--param", "rho=28",
                       "--start", "1,1,1", "--t-end", "200", "--transient", "20", "--json")
    res = json.loads(out)
    assert code == 0 and len(res["exponents"]) == 3 and res["exponents"][0] > 0.5


@pytest.mark.parametrize("args, message", [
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
])
def test_bad_input_is_refused_with_the_value_named(capsys, args, message):
    code, out, err = run(capsys, "lyap", *args)
    assert code == 2 and out == ""
    assert message in err


def test_non_number_is_refused_by_the_installed_command():
    proc = subprocess.run([sys.executable, "-m", "robochaos.cli", "lyap", "--Kp", "abc"],
                          capture_output=True, text=True)
    assert proc.returncode == 2 and "must be a number, got 'abc'" in proc.stderr
