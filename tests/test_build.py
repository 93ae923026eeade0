"""The kernel cache: content-hash keys, atomic concurrent builds, explained failures."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT

from robochaos.runtime import build


@pytest.fixture
def private_cache(tmp_path, monkeypatch):
    """An empty kernel cache, and -O0 (the flags are part of the key): the build machinery's tests
    compile in half the time, and nothing they build is loaded by a test that needs its speed."""
    monkeypatch.setenv("ROBOCHAOS_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("ROBOCHAOS_CFLAGS", "-O0")
    return tmp_path / "cache"


def test_second_load_reuses_the_cached_module(pd):
    path = build.build(pd.directory)
    mtime = path.stat().st_mtime_ns
    assert build.build(pd.directory) == path and path.stat().st_mtime_ns == mtime
    assert build.load(pd.directory) is pd.kernels


def test_key_is_stable_and_covers_the_engine_and_the_opt_in_flags(pd, tmp_path, monkeypatch):
    """The same inputs give the same key (a cache hit); the engine source and ROBOCHAOS_CFLAGS each
    change it (a binary built from another engine or with other flags is never reused)."""
    text = (pd.directory / "kernels.pxi").read_text()
    key = build.build_key(text)
    assert build.build_key(text) == key
    monkeypatch.setenv("ROBOCHAOS_CFLAGS", "-march=native")
    assert build.build_key(text) != key
    monkeypatch.delenv("ROBOCHAOS_CFLAGS")
    engine = tmp_path / "engine"
    shutil.copytree(build.ENGINE_DIR, engine)
    with open(engine / build.ENGINE_PARTS[-1], "a") as fh:
        fh.write("\n# another engine\n")
    monkeypatch.setattr(build, "ENGINE_DIR", engine)
    assert build.build_key(text) != key


def test_two_processes_building_at_once_both_succeed(private_cache, tmp_path):
    """Both load the module; one builds it, the other waits for it (one compile, not two)."""
    src = tmp_path / "pd"
    shutil.copytree(ROOT / "generated" / "pd", src)
    code = "import sys; from robochaos.runtime import build; m = build.load(sys.argv[1]); print(m.info()['N'])"
    env = {**os.environ, "ROBOCHAOS_CACHE": str(private_cache)}
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", code, str(src)], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
        )
        for _ in range(2)
    ]
    outs = [p.communicate(timeout=300) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    assert [o[0].strip() for o in outs] == ["4", "4"]
    assert sum(o[1].count("compiling the kernels") for o in outs) == 1, outs
    modules = [p for p in (private_cache / "kernels").glob("rc_pd_*") if p.suffix not in (".sha256", ".building")]
    assert len(modules) == 1 and not list((private_cache / "kernels").glob("build-*"))
    assert build._verified(modules[0])


def test_failed_build_reports_command_output_and_keeps_folder(private_cache, tmp_path):
    src = tmp_path / "broken"
    src.mkdir()
    (src / "kernels.pxi").write_text("cdef enum:\n    N = 1\nthis is not cython\n")
    with pytest.raises(build.BuildError) as info:
        build.build(src)
    err = info.value
    assert "cython" in " ".join(err.command) and "broken" in str(err)
    assert err.output and os.path.isdir(err.folder)
    assert "build folder kept at" in str(err)


def test_the_compiler_and_linker_come_from_python_or_the_environment(monkeypatch):
    """sysconfig's CC and LDSHARED by default; $CC replaces the compiler at the head of LDSHARED (as
    setuptools does); $LDSHARED replaces the link line; each is part of the cache key."""
    config = {"CC": "gcc -pthread", "LDSHARED": "gcc -pthread -shared -L/opt/py/lib", "CCSHARED": "-fPIC"}
    monkeypatch.setattr(build, "_config", lambda name: config.get(name, ""))
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.delenv("LDSHARED", raising=False)
    assert build._compiler() == ["gcc", "-pthread"] and build._pic() == ["-fPIC"]
    assert build._linker() == ["gcc", "-pthread", "-shared", "-L/opt/py/lib"]
    monkeypatch.setattr(build, "_compiler_version", lambda: "some compiler 1.0")
    key = build.build_key("kernels")
    monkeypatch.setenv("CC", "clang")
    assert build._compiler() == ["clang"] and build._linker() == ["clang", "-shared", "-L/opt/py/lib"]
    assert build.build_key("kernels") != key
    monkeypatch.setenv("LDSHARED", "ld.lld -shared")
    assert build._linker() == ["ld.lld", "-shared"]


@pytest.mark.parametrize(
    "python_compiler, cc, version, kind",
    [
        ("GCC 12.2.0", "gcc -pthread", "gcc (Debian 12.2.0-14) 12.2.0", "gcc"),
        ("Clang 17.0.6", "clang", "Ubuntu clang version 17.0.6", "clang"),
        (
            "MSC v.1938 64 bit (AMD64)",
            "",
            "Microsoft (R) C/C++ Optimizing Compiler Version 19.38.33133 for x64",
            "msvc",
        ),
    ],
)
def test_the_flags_and_commands_follow_the_compiler_python_reports(monkeypatch, python_compiler, cc, version, kind):
    """Faked configurations: a gcc and a clang build of Python take the same bit-for-bit flags
    (no contraction into fused multiply-adds); a Windows build (platform.python_compiler() says MSC,
    sysconfig has no CC) compiles with cl /c /fp:precise and links a DLL exporting the module's
    init, with no gcc flag and no -lm; each is its own cache key."""
    import platform

    config = {"CC": cc, "LDSHARED": f"{cc} -shared", "CCSHARED": "-fPIC"} if cc else {}
    monkeypatch.setattr(build, "_config", lambda name: config.get(name, ""))
    monkeypatch.setattr(platform, "python_compiler", lambda: python_compiler)
    monkeypatch.setattr(build, "_version_of", lambda compiler: version)
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.delenv("LDSHARED", raising=False)
    assert build.family() == kind
    (step1, compile_), (step2, link) = build.commands("rc_x", ".pyd" if kind == "msvc" else ".so")
    assert (step1, step2) == ("compiling", "linking")
    if kind == "msvc":
        assert compile_[0] == "cl" and "/c" in compile_ and "/fp:precise" in compile_ and "/Forc_x.obj" in compile_
        assert not any(f.startswith("-f") for f in compile_) and "-lm" not in link
        assert link[:3] == ["link", "/nologo", "/DLL"] and "/EXPORT:PyInit_rc_x" in link and "/OUT:rc_x.pyd" in link
    else:
        assert compile_[: len(cc.split())] == cc.split() and "-ffp-contract=off" in compile_ and link[-1] == "-lm"
    key = build.build_key("kernels")
    monkeypatch.setattr(build, "_version_of", lambda compiler: f"{version} (another build)")
    assert build.build_key("kernels") != key  # the compiler's version is part of the key


def test_this_machines_compiler_is_gcc_with_the_default_flags():
    """-O1, and -O3 for large kernels (runtime/build.py: LARGE_KERNELS)."""
    assert build.family() == "gcc" and build.cflags() == build.CFLAGS
    assert build.cflags(build.LARGE_KERNELS - 1) == build.CFLAGS and build.cflags(build.LARGE_KERNELS)[0] == "-O3"
    assert "-O3" in build.commands("rc_x", ".so", build.LARGE_KERNELS)[0][1]


def _has_avx2() -> bool:
    """Whether this processor has AVX2, by the kernel's word (/proc/cpuinfo), not the compiler's."""
    cpuinfo = Path("/proc/cpuinfo")
    return cpuinfo.is_file() and any(
        line.startswith("flags") and "avx2" in line.split() for line in cpuinfo.read_text().splitlines()
    )


@pytest.mark.skipif(not Path("/proc/cpuinfo").is_file(), reason="no /proc/cpuinfo to ask")
def test_large_kernels_get_avx2_where_the_processor_has_it():
    """-mavx2 on the large kernels exactly where /proc/cpuinfo lists avx2 (the compiler is asked);
    never on the small ones; a compiler that cannot be asked gives none."""
    assert ("-mavx2" in build.cflags(build.LARGE_KERNELS)) == _has_avx2()
    assert "-mavx2" not in build.cflags(build.LARGE_KERNELS - 1)
    assert build._wide_vectors(("/nonexistent/cc",)) == ()


@pytest.mark.slow
def test_another_compiler_command_builds_a_working_module(private_cache, pd):
    """`CC=cc` (another spelling, another key) compiles and links through the same configuration."""
    env = {**os.environ, "ROBOCHAOS_CACHE": str(private_cache), "CC": "cc"}
    code = "import sys; from robochaos.runtime import build; print(build.load(sys.argv[1]).info()['N'])"
    proc = subprocess.run(
        [sys.executable, "-c", code, str(pd.directory)], env=env, capture_output=True, text=True, timeout=300
    )
    assert proc.returncode == 0 and proc.stdout.strip() == "4", proc.stderr


def test_the_engine_takes_its_status_codes_from_the_one_table(pd, monkeypatch):
    """The engine defines no ST_* itself and uses only codes of runtime/status.py, whose enum is
    written into every build (so a new code cannot be added to one side only); a changed table
    changes the build key and the engine digest. The compiled module answers with those codes:
    a step budget of 10 is `max_steps`."""
    import re

    from robochaos.runtime import status

    engine = build.engine_source()
    assert not re.search(r"^\s*ST_\w+\s*=", engine, re.M)
    assert set(re.findall(r"\bST_\w+\b", engine)) <= set(re.findall(r"\bST_\w+\b", status.engine_enum()))
    text = (pd.directory / "kernels.pxi").read_text()
    key, digest = build.build_key(text), build.engine_digest()
    monkeypatch.setitem(status.CODES, 6, ("another", "a new outcome"))
    assert build.build_key(text) != key and build.engine_digest() != digest
    monkeypatch.delitem(status.CODES, 6)
    c = pd.constants({"Kp": 54.0, "Kv": 1.0})
    *_, code, _t, _n = pd.kernels.flow(c, pd.start("rest", c), 0.0, 100.0, rtol=1e-8, atol=1e-10, max_steps=10)
    assert status.CODES[code][0] == "max_steps"


def test_the_engine_is_in_parts_each_under_400_lines():
    """runtime/engine/ holds the engine's parts by job, each under 400 lines, every one included."""
    parts = sorted(p.name for p in build.ENGINE_DIR.glob("*.pxi"))
    assert parts == sorted(build.ENGINE_PARTS)
    assert all(len((build.ENGINE_DIR / p).read_text().splitlines()) < 400 for p in parts)


@pytest.mark.parametrize("flags", ["-O0", pytest.param("-O3", marks=pytest.mark.slow), "-O3 -mavx2"])
def test_the_numbers_do_not_depend_on_how_the_kernels_were_built(flags, monkeypatch):
    """A spectrum and an orbit at -O0, -O3 and -O3 -mavx2 (the large kernels' flags, where the
    processor has AVX2) are the default build's, bit for bit (no contraction into fused
    multiply-adds, no fast-math). Each build sits in the normal cache under its own key."""
    import robochaos

    if "-mavx2" in flags and not _has_avx2():
        pytest.skip("this processor has no AVX2")

    def run():
        model = robochaos.Model(robochaos.load("pd").directory)  # a fresh Model: its kernels loaded anew
        res = robochaos.lyapunov(model, {"Kp": 54, "Kv": 1}, t_end=300.0, transient=50.0)
        orb = robochaos.orbit(model, {"Kp": 54, "Kv": 4})
        return res.exponents, orb.state.tolist(), [complex(z) for z in orb.multipliers]

    default, module = run(), build.build(robochaos.load("pd").directory)
    monkeypatch.setenv("ROBOCHAOS_CFLAGS", flags)
    assert build.build(robochaos.load("pd").directory) != module  # another build
    assert run() == default
