"""Quick iteration on a system of one's own: editing a default, a bound, a description, a label,
a unit or a named start of a system file derives no equation again (the derivation's expensive
stage is cached by the equations alone) and compiles nothing (the kernels hold the equations
alone, the starts are evaluated in plain Python from constants.py), while an edit of the
equations derives and compiles a new module; each stage and compile says so on stderr."""

from __future__ import annotations

import numpy as np

import robochaos
from robochaos.runtime import build

FILE = '''
import sympy as sp
from robochaos.derive.system import Parameter, System

t = sp.Symbol("t", real=True)
x, y, z = sp.symbols("x y z", real=True)
s, r, b = sp.symbols("s r b", real=True)
system = System(
    name="iteration_lorenz",
    description="DESCRIPTION",
    time=t,
    states=(x, y, z),
    state_labels=LABELS,
    parameters=(Parameter(s, 10.0, "sigma"), Parameter(r, DEFAULT, "rho", 0, "positive"), Parameter(b, 8 / 3.0, "beta")),
    rhs=(s * (y - x), x * (r - z) - y, x * y - b * z),
    starts={"off": START},
)
'''


def write(path, **edit):
    values = {"DESCRIPTION": "Lorenz", "LABELS": '("x", "y", "z")', "DEFAULT": "28.0", "START": "(1, 1, 1)", **edit}
    text = FILE
    for key, value in values.items():
        text = text.replace(key, value)
    path.write_text(text)


def test_editing_metadata_or_a_start_compiles_nothing(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("ROBOCHAOS_CACHE", str(tmp_path / "cache"))  # empty: the compiles are this test's
    monkeypatch.setenv("ROBOCHAOS_CFLAGS", "-O0")  # (the flags are part of the key) half the compile time
    path = tmp_path / "mine.py"
    write(path)
    first = robochaos.load(str(path))
    module = build.build(first.directory)
    capsys.readouterr()
    edits: dict = {}
    for edit in (
        {"DEFAULT": "30.0"},
        {"DESCRIPTION": "my Lorenz"},
        {"LABELS": '("u", "v", "w")'},
        {"START": "(2, 0, 5)"},
    ):
        edits.update(edit)  # each edit on top of the ones before
        write(path, **edits)
        model = robochaos.load(str(path))
        assert build.build(model.directory) == module, edit  # the same compiled module
        model.kernels  # noqa: B018 (loaded: nothing compiled)
        err = capsys.readouterr().err
        assert "compiling" not in err and "Jacobian" not in err, edit  # nothing compiled, nothing re-derived
        assert "the equations' derivation reused" in err, edit
    assert model.state_labels == ["u", "v", "w"] and model.parameter("r")["default"] == 30.0
    np.testing.assert_array_equal(model.start("off", model.constants()), [2.0, 0.0, 5.0])  # the edited start
    res = robochaos.lyapunov(model, {"r": 28.0}, start="off", t_end=300.0, transient=50.0)
    assert 0.7 < res.exponents[0] < 1.1  # Lorenz's 0.906, on the window
    path.write_text(path.read_text().replace("x * y - b * z", "x * y - 2 * b * z"))  # the equations
    edited = robochaos.load(str(path))
    assert build.build(edited.directory) != module
    assert "compiling the kernels of iteration_lorenz" in capsys.readouterr().err
