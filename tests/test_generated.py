"""generated/ is what `make derive` writes, byte for byte, whatever the hash seed."""

import os
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT


def _derive_into(out, seed):
    """A full derivation (own empty cache) into `out` under PYTHONHASHSEED=seed."""
    env = {**os.environ, "PYTHONHASHSEED": str(seed), "ROBOCHAOS_CACHE": str(out.parent / f"cache{seed}")}
    subprocess.run(
        [sys.executable, "-m", "robochaos.derive", "--out", str(out)], check=True, env=env, capture_output=True
    )
    return {p.relative_to(out): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def derived(tmp_path_factory):
    """A full derivation under PYTHONHASHSEED=4242 (the committed files were written under another)."""
    return _derive_into(tmp_path_factory.mktemp("seed4242") / "out", 4242)


def test_committed_generated_files_are_up_to_date(derived):
    """A rerun is byte-identical to what is committed, under a hash seed of its own."""
    assert len(derived) >= 4
    for name, data in derived.items():
        committed = ROOT / "generated" / name
        assert committed.read_bytes() == data, f"generated/{name} is stale: run `make derive`"
    committed = {p.relative_to(ROOT / "generated") for p in (ROOT / "generated").rglob("*") if p.is_file()}
    assert committed - {Path("__init__.py")} <= set(derived), "generated/ holds files derive does not write"


@pytest.mark.slow
def test_rerun_is_byte_identical_under_different_hash_seeds(derived, tmp_path):
    """Two derivations under two set hash seeds (the fast test compares one with the committed files)."""
    again = _derive_into(tmp_path / "out", 0)
    assert again.keys() == derived.keys()
    for name in again:
        assert again[name] == derived[name], f"{name} differs between PYTHONHASHSEED=0 and 4242"


def test_every_generated_file_carries_a_banner(derived):
    """The banner opens the file: the first line of a kernel or document, the first key of a manifest."""
    import json

    for name, data in derived.items():
        text = data.decode()
        if name.suffix == ".json":
            first_key, banner = next(iter(json.loads(text).items()))
            assert first_key == "generated_by" and banner.startswith("make derive") and "do not edit" in banner, name
        else:
            first = text.splitlines()[0]
            assert "GENERATED FILE - DO NOT EDIT" in first and "make derive" in first, name


def test_a_user_file_is_derived_beside_the_user_never_into_generated(tmp_path, monkeypatch, capsys):
    """`python -m robochaos.derive --slowflow FILE` without --out writes ./derived/<name>; an --out
    inside the project's generated/ is refused (exit 2, nothing written)."""
    from robochaos.base.paths import generated_dir
    from robochaos.derive.__main__ import main

    before = sorted(p.name for p in generated_dir().iterdir())
    monkeypatch.chdir(tmp_path)
    assert main(["--slowflow", str(ROOT / "examples" / "duffing.py")]) == 0
    assert (tmp_path / "derived" / "duffing_slowflow" / "derivation.md").is_file()
    assert main(["--slowflow", str(ROOT / "examples" / "duffing.py"), "--out", str(generated_dir() / "mine")]) == 2
    assert "rewritten only by `make derive`" in capsys.readouterr().err
    assert sorted(p.name for p in generated_dir().iterdir()) == before
