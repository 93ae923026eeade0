"""The preview (robochaos.preview, --preview): every kernel function in plain Python over the
generated equations.py, so that any command runs without a compiler. Its claim is the compiled
engine's numbers: the same expressions and the same algorithm line for line, so the same steps,
checked here bit for bit against the compiled kernels (the harmonics, by an FFT instead of the
engine's DFT, to rounding)."""

from __future__ import annotations

import json

import numpy as np
import pytest

import robochaos
from robochaos.base.preview import previewing
from robochaos.runtime import preview as preview_engine
from robochaos.runtime.model import load_model, load_slow_flow

LYAP = dict(rtol=1e-6, atol=1e-9, qr_interval=1.0, max_norm=1e8, max_steps=4_000_000, record=20, stop_k=3.0,
            stop_delta=0.0)  # fmt: skip


def both(model):
    """(the compiled kernels, the preview's) of one model."""
    return model._compiled, preview_engine.load(model.directory, len(model.params), model.name)


@pytest.mark.parametrize("name", ["pd", "model", "pd_slowflow", "lorenz"])
def test_the_equations_are_the_kernels_bit_for_bit(name, rng, user_model):
    model = {"pd_slowflow": lambda: load_slow_flow("pd", "consistent"), "lorenz": lambda: user_model("lorenz")}.get(
        name, lambda: load_model(name)
    )()
    compiled, python = both(model)
    p = model.parameter_vector()
    c = compiled.derived(p)
    np.testing.assert_allclose(python.derived(p), c, rtol=1e-14)  # the root finders differ in the last bits
    for _ in range(20):
        t, y = rng.uniform(0, 7), rng.normal(size=model.n)
        for kernel in ("rhs", "jacobian", "errors", "divergence"):
            np.testing.assert_array_equal(getattr(python, kernel)(t, y, c), getattr(compiled, kernel)(t, y, c))
        V = rng.normal(size=(model.n, 2))
        for a, b in zip(python.variational(t, y, V, c), compiled.variational(t, y, V, c)):
            np.testing.assert_array_equal(a, b)


def test_the_engine_takes_the_compiled_steps(pd):
    """Integration, flow map, a chaotic Lyapunov window (where a last bit would grow into every
    digit), shooting, the symmetry test and the harmonics of the PD robot."""
    compiled, python = both(pd)
    c = pd.constants({"Kp": 54.0, "Kv": 1.0})
    y0 = np.array([0.1, -0.2, 0.3, 0.05])
    times = np.linspace(0.0, 30.0, 7)
    a, b = compiled.integrate(c, y0, times, 1e-8, 1e-10), python.integrate(c, y0, times, 1e-8, 1e-10)
    np.testing.assert_array_equal(a[0], b[0])
    assert a[1:] == b[1:]  # status, t_stop, steps, rejections, evaluations
    for x, z in zip(compiled.flow(c, y0, 0.0, 7.0, rtol=1e-8, atol=1e-10), python.flow(c, y0, 0.0, 7.0, rtol=1e-8,
                                                                                        atol=1e-10)):  # fmt: skip
        np.testing.assert_array_equal(x, z)
    kw = dict(t0=0.0, transient=20.0, t_end=100.0, m=4, nblocks=5, stop_min=0, **LYAP)
    a, b = compiled.lyapunov(c, y0, **kw), python.lyapunov(c, y0, **kw)
    assert a["block_sums"][:, 0].sum() > 0  # chaotic: a difference would not stay small
    assert a.keys() == b.keys()
    for key in a:
        np.testing.assert_array_equal(np.asarray(a[key]), np.asarray(b[key]), err_msg=key)

    c = pd.constants({"Kp": 54.0, "Kv": 4.0})
    T = 2 * np.pi
    start = compiled.integrate(c, np.zeros(4), [0.0, 20 * T], 1e-9, 1e-12)[0][-1]
    kw = dict(rtol=1e-9, atol=1e-12, tol=1e-9, max_iter=20, max_start=0.0)
    a, b = compiled.shoot(c, start, 0.0, T, None, **kw), python.shoot(c, start, 0.0, T, None, **kw)
    assert a[3] > 0 and a[2] < 1e-9  # Newton took steps and converged
    for x, z in zip(a, b):
        np.testing.assert_array_equal(x, z)
    signs = pd.symmetry["signs"]
    kw = dict(rtol=1e-9, atol=1e-12, sym_tol=1e-6)
    for x, z in zip(compiled.symmetry(c, a[0], 0.0, T / 2, signs, **kw), python.symmetry(c, a[0], 0.0, T / 2, signs,
                                                                                          **kw)):  # fmt: skip
        np.testing.assert_array_equal(x, z)
    h = compiled.harmonics(c, a[0], 0.0, T, 64, 5, None, rtol=1e-9, atol=1e-12)
    g = python.harmonics(c, a[0], 0.0, T, 64, 5, None, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(g[0], h[0], atol=1e-12)
    np.testing.assert_array_equal(g[1], h[1])
    assert g[2:] == h[2:]


def test_continuation_along_a_line_and_fixed_points():
    """The Floquet map's continuation along a line, and Newton on a slow flow's fixed points."""
    model = load_model("pd")
    compiled, python = both(model)
    rows = np.array([model.constants({"Kp": 54.0, "Kv": kv}) for kv in (4.0, 3.9, 3.8)])
    T = 2 * np.pi
    x0 = compiled.integrate(rows[0], np.zeros(4), [0.0, 20 * T], 1e-9, 1e-12)[0][-1]
    kw = dict(t0=0.0, k=1, signs=model.symmetry["signs"], half=False, rtol=1e-9, atol=1e-12, tol=1e-9, max_iter=20,
              m=16, nh=3, sym_tol=1e-6)  # fmt: skip
    a = compiled.continue_line(rows, [4.0, 3.9, 3.8], [x0], [4.05], **kw)
    b = python.continue_line(rows, [4.0, 3.9, 3.8], [x0], [4.05], **kw)
    assert a["n"] == b["n"] >= 1 and a["failed"] == b["failed"]
    for key in ("state", "Phi", "DH", "residual", "iterations", "nsteps", "symmetric", "amplitude"):
        np.testing.assert_array_equal(a[key], b[key], err_msg=key)
    np.testing.assert_allclose(a["harmonics"], b["harmonics"], atol=1e-12)

    flow = load_slow_flow("pd", "consistent")
    compiled, python = both(flow)
    c = flow.constants()
    starts = np.random.default_rng(3).normal(scale=0.5, size=(6, flow.n))
    for x, z in zip(compiled.newton(c, starts, 1e-12), python.newton(c, starts, 1e-12)):
        np.testing.assert_array_equal(x, z)


@pytest.mark.parametrize(
    "name, parameter, value, fixed", [("pd", "Kv", 4.0, {"Kp": 54.0}), ("duffing", "Omega", 0.9, {"F": 0.3})]
)
def test_the_arclength_corrector(user_model, name, parameter, value, fixed):
    """Pseudo-arclength's corrector from a point off the branch, on the PD robot in Kv and on
    Duffing's oscillator in Omega (the period moving with the parameter)."""
    model = load_model(name) if name == "pd" else user_model(name)
    compiled, python = both(model)
    orbit = robochaos.orbit(model, {**fixed, parameter: value})
    c = model.constants({**fixed, parameter: value})
    z = np.append(orbit.state * 1.001, value + 0.01)
    v = np.append(np.zeros(model.n), 1.0)
    kw = dict(rtol=1e-9, atol=1e-12, tol=1e-9, noise_share=100.0, max_iter=8, fd_step=1e-7, segments=1)
    ip = model.parameter_names.index(parameter)
    a = compiled.arclength_correct(c, ip, 0.0, 0.0, 1, z, v, **kw)
    b = python.arclength_correct(c, ip, 0.0, 0.0, 1, z, v, **kw)
    assert a[5] and a[4] >= 1 and a[0][-1] == pytest.approx(value + 0.01, abs=1e-12)  # converged, on v's plane
    for x, y in zip(a, b):
        np.testing.assert_array_equal(x, y)
    # multiple shooting over three spans of the period, from one run and from given starts, the
    # orbit sampled 8 times a segment
    starts = None
    for _ in range(2):
        kw3 = dict(kw, segments=3, starts=starts, samples=8)
        a3 = compiled.arclength_correct(c, ip, 0.0, 0.0, 1, z, v, **kw3)
        b3 = python.arclength_correct(c, ip, 0.0, 0.0, 1, z, v, **kw3)
        assert a3[5] and a3[1].shape == (3, model.n) and a3[9].shape == (3, model.n, model.n)
        assert a3[11].shape == (24, model.n) and b[11] is None
        for x, y in zip(a3, b3):
            np.testing.assert_array_equal(x, y)
        np.testing.assert_allclose(a3[0], a[0], atol=1e-7)  # the same orbit as single shooting's
        np.testing.assert_array_equal(a3[11][::8], a3[8])  # each segment's samples begin at its start
        starts = a3[8] + [[0.0], [1e-3], [-1e-3]]  # the segments' starts found, moved


MINE = """
import sympy as sp
from robochaos.derive.system import Parameter, System

t = sp.Symbol("t", real=True)
x, v = sp.symbols("x v", real=True)
mu, F, w = sp.symbols("mu F w", real=True)
system = System(
    name="preview_vdp",
    time=t,
    states=(x, v),
    parameters=(Parameter(mu, 1.0, "damping"), Parameter(F, 0.5, "forcing"), Parameter(w, 1.1, "frequency", 0, "positive")),
    rhs=(v, mu * (1 - x**2) * v - x + F * sp.cos(w * t)),
    period=2 * sp.pi / w,
    starts={"off": (1, 0)},
)
"""


def test_a_new_system_runs_without_a_compiler(tmp_path, monkeypatch, capsys):
    """Through the API and the CLI, a new file's spectrum compiles nothing under the preview; its
    results record the engine; compiled afterwards, the same exponents to the bit."""
    monkeypatch.setenv("ROBOCHAOS_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("ROBOCHAOS_CFLAGS", "-O0")  # the compiled run below: half the compile time
    path = tmp_path / "mine.py"
    path.write_text(MINE)
    with robochaos.preview():
        assert previewing()
        res = robochaos.lyapunov(str(path), {"F": 1.2}, "off", t_end=120.0, transient=20.0)
    assert not previewing()
    assert not (tmp_path / "cache" / "kernels").exists()  # nothing compiled
    assert res.settings["kernels"] == "preview:preview_vdp"
    compiled = robochaos.lyapunov(str(path), {"F": 1.2}, "off", t_end=120.0, transient=20.0)
    np.testing.assert_array_equal(res.exponents, compiled.exponents)
    assert res.verdict == compiled.verdict and compiled.settings["kernels"] != res.settings["kernels"]

    out = tmp_path / "t.nc"
    from robochaos.cli import main

    monkeypatch.setenv("ROBOCHAOS_CACHE", str(tmp_path / "cache2"))
    capsys.readouterr()
    argv = [
        "trajectory",
        "--system",
        str(path),
        "--param",
        "F=1.2",
        "--t-end",
        "50",
        "--transient",
        "10",
        "--out",
        str(out),
        "--preview",
    ]
    assert main(argv) == 0
    assert "preview" in capsys.readouterr().err and not previewing()  # the switch is the command's
    assert not (tmp_path / "cache2" / "kernels").exists()
    import xarray as xr

    with xr.open_dataset(out) as ds:
        assert json.loads(ds.attrs["versions"])["engine"] == "preview"
        states = [ds[name].values for name in ("x", "v")]
        assert all(np.isfinite(values).all() and values.size > 100 for values in states)


FAULTS = """
import sympy as sp
from robochaos.derive.system import System

t, x = sp.symbols("t x", real=True)
system = System(name="preview_faults", time=t, states=(x,), parameters=(), rhs=(-1 - sp.sqrt(x) - x * sp.log(x),),
                starts={"one": (1,)})
"""


def test_a_math_error_is_a_nonfinite_value_as_in_the_kernels(tmp_path, monkeypatch):
    """x' = -1 - sqrt(x) - x log x reaches x = 0 and fails there: math raises on log(0) and on the
    root of a negative number where C returns an infinity or a NaN; the preview's run ends as the
    compiled one does (the same status, time and steps), and a kernel evaluated there is NaN."""
    monkeypatch.setenv("ROBOCHAOS_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("ROBOCHAOS_CFLAGS", "-O0")
    path = tmp_path / "faults.py"
    path.write_text(FAULTS)
    model = robochaos.load(str(path))
    compiled, python = both(model)
    c = compiled.derived([])
    for y in ([-1.0], [0.0]):
        assert np.isnan(python.rhs(0.0, y, c)).all() and not np.isfinite(compiled.rhs(0.0, y, c)).all()
    a = compiled.integrate(c, [1.0], [0.0, 10.0], 1e-8, 1e-10)
    b = python.integrate(c, [1.0], [0.0, 10.0], 1e-8, 1e-10)
    assert a[1] != 0 and a[1:] == b[1:]  # a failure, the same one at the same time
    np.testing.assert_array_equal(a[0], b[0])


def test_a_folder_without_equations_is_refused_by_name(tmp_path):
    (tmp_path / "system.json").write_text("{}")
    with pytest.raises(FileNotFoundError, match="equations.py is missing: regenerate"):
        preview_engine.load(tmp_path, 0, "x")
