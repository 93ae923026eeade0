"""The README's example commands run as written and do what their comments say: each through the
CLI's `main`, in a scratch folder, with the grids and sample counts shrunk where the example's
would be slow (a FROM:TO:COUNT count to at most 3, `--starts` to 4, `--resolution` to 8); a map's
file holds the point count its axes give. The examples that derive or compile a system of their
own, or run many continuations, are slow checks."""

from __future__ import annotations

import math
import re
import shlex

import pytest
import xarray as xr
from conftest import ROOT

from robochaos.cli import main

SLOW = (
    "robot3r",
    "arm3r_dh",
    "elbow3",
    "puma560",
    "--curve",
    "--branches",
    " audit ",
    "--kind cycle",
    "continue --param Kv=4:0.5",
)
SHRINK = {"--starts": "4", "--resolution": "8", "--chaos-samples": "60", "--samples": "601"}


def commands() -> list[str]:
    block = (ROOT / "README.md").read_text().split("## Use", 1)[1].split("The same from Python", 1)[0]
    return [line.strip() for line in block.splitlines() if line.strip().startswith(".venv/bin/robochaos")]


def shrunk(line: str) -> list[str]:
    words = shlex.split(line.split(" # ")[0].split("   #")[0], comments=True)[1:]
    out = []
    for i, w in enumerate(words):
        if i and words[i - 1] in SHRINK:
            w = SHRINK[words[i - 1]]
        w = re.sub(r"(:[-\d.]+:)(\d+)$", lambda m: m.group(1) + str(min(int(m.group(2)), 3)), w)
        out.append(w.replace("examples/", f"{ROOT / 'examples'}/"))
    return out


def count(argv: list[str]) -> int:
    """The points a map's axes give: each FROM:TO:COUNT or list, the paper's grid where none."""
    sizes = []
    for i, w in enumerate(argv):
        if argv[i - 1] in ("--kp", "--kv", "--omega", "--e", "--axis"):
            text = w.split("=", 1)[-1]
            if ":" in text:
                sizes.append(int(text.split(":")[2]))
            elif "," in text:
                sizes.append(len(text.split(",")))
    return math.prod(sizes) if sizes else 51 * 21


@pytest.mark.parametrize(
    "line",
    [pytest.param(c, marks=pytest.mark.slow) if any(s in f" {c} " for s in SLOW) else c for c in commands()],
)
def test_the_readme_example_runs(line, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "out").mkdir()
    argv = shrunk(line)
    if argv == ["--version"]:
        with pytest.raises(SystemExit) as stop:
            main(argv)
        assert stop.value.code == 0 and "robochaos" in capsys.readouterr().out
        return
    if argv[0] == "plot":  # draws the map of the example before it
        assert main(["map", "--controller", "pd", "--omega", "2", "--kp", "0:100:3", "--kv", "0:20:2",
                     "--method", "both", "--out", "out/pd_omega2.nc", "--quiet"]) == 0  # fmt: skip
    assert main(argv) == 0, capsys.readouterr().err[-2000:]
    for flag in ("--plot", "--out"):
        if flag in argv:
            path = tmp_path / argv[argv.index(flag) + 1]
            assert path.exists() and path.stat().st_size > 0, path
    if argv[0] == "map":
        path = tmp_path / (
            argv[argv.index("--out") + 1] if "--out" in argv else next((tmp_path / "out").glob("map_*.nc"))
        )
        with xr.open_dataset(path, engine="scipy") as ds:
            dims = [d for d in ds.dims if d in ("Kp", "Kv", "Omega", "e", "rho", "sigma")]
            assert math.prod(ds.sizes[d] for d in dims) == count(argv)


def test_every_readme_command_is_checked():
    """The README has the commands this file runs (a renamed section would leave none)."""
    assert len(commands()) >= 25 and all(shrunk(c) for c in commands())
