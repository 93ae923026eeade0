"""Compile a system's generated kernels with the engine into an extension module, cached.

The compiler and the link step are the interpreter's own build configuration (sysconfig's CC,
CCSHARED and LDSHARED, as setuptools uses them; $CC and $LDSHARED override them the same way),
so another C compiler or Python build works. The cache key is a content hash of everything the
binary depends on (the kernels, the engine, the compiler and its flags, the Cython and Python
versions). A build happens in a private
temporary folder inside the cache and is moved into place with os.replace, under a lock on
`<module>.building`: a second process asking for a module being built waits for it instead of
building it again, and none can corrupt the cache; modules are loaded by path under a name that
contains the hash, so a rebuilt module is never confused with an old one. A digest written
beside each module is checked before it is loaded; a module that does not match is rebuilt.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from functools import cache
from pathlib import Path

from ..base.errors import RobochaosError
from ..base.locks import exclusive
from ..base.paths import cache_root, module_from_file
from ..base.roots import MAX_DEGREE
from .settings import BUDGET_TIME, MAX_NORM, MAX_STEPS
from .status import engine_enum

# the engine, in parts by job, included in this order after the kernels (runtime/engine/*.pxi)
ENGINE_DIR = Path(__file__).with_name("engine")
ENGINE_PARTS = ("integrator.pxi", "tangent.pxi", "linalg.pxi", "orbits.pxi", "continuation.pxi", "wrappers.pxi")
# what the kernels call, included before them: the RealRoot finder and a mass matrix's solve
HELPERS = (Path(__file__).with_name("roots.pxi"), Path(__file__).with_name("solve.pxi"))
KERNELS = "kernels.pxi"
PRELUDE = "prelude.pxi"  # the engine's ST_* codes (runtime/status.py) and MAX_ROOT_DEGREE, for each build

# -O1: measured on this engine with the built-in systems' kernels, -O3 compiles in twice the time
# (13 s a module against 7 s, Cython included) for no speed (the PD Lyapunov spectrum 0.099 s against 0.100 s, the 51 x 21 full map
# 2.42 s against 2.13 s, the Floquet map 0.44 s against 0.40 s), with the same bits.
# -ffp-contract=off: no fused multiply-add, so no optimisation level changes a number
# (tests/test_build.py compares -O0, the default and -O3 bit for bit). An -march with FMA can:
# -O2 -march=native changed the PUMA 560's exponents in their last digits here (the PD robot's
# kept their bits), -march=native -mno-fma and -mavx2 did not. Without -ffast-math:
# fast-math would drop the isfinite() checks that report divergence. -fno-math-errno only lets gcc
# inline sqrt; it changes no result.
CFLAGS = ("-O1", "-ffp-contract=off", "-fno-math-errno", "-Wno-unused-function")
# -O3 where the kernels are large (an arm of several joints: the PUMA 560's are 0.3 MB of source),
# whose variational kernel is most of a run's time: there -O3 pays (measured at f4b4f62, 2 cores:
# the PUMA's 12-exponent spectrum 2.47 s against 3.03 s at -O1, its compile 34 s against 19 s).
LARGE_KERNELS = 100_000  # characters of kernels.pxi
LARGE_CFLAGS = ("-O3", *CFLAGS[1:])
# and AVX2 there, where the machine has it (`_wide_vectors`): -O3's vectorised loops (the tangent
# vectors' products and the integrator's stages) four doubles wide instead of two. -mavx2 enables
# no FMA (-mfma does), so the numbers keep their bits (tests/test_build.py). Measured at 517a50b,
# this 2-core machine, best of three, alternated: the PUMA 560's 12 exponents 1.31 and 1.46 s
# against 1.95 and 1.95 s without.
WIDE = ("-mavx2",)
# MSVC (Windows): /O2, its usual optimisation; /fp:precise keeps the IEEE order of operations and
# contracts nothing into fused multiply-adds (that is /fp:contract, not asked for); C4505 is the
# unused-function warning Cython's output raises.
MSVC_FLAGS = ("/nologo", "/O2", "/fp:precise", "/wd4505")
DIRECTIVES = (
    "# cython: language_level=3, boundscheck=False, wraparound=False, cdivision=True, "
    "initializedcheck=False, nonecheck=False"
)

_loaded: dict = {}


class BuildError(RobochaosError, RuntimeError):
    """A failed compile: carries the command, the compiler's output and the kept build folder; its
    message is one line, the first error, with the whole output in the folder's build.log."""

    def __init__(self, step, command, output, folder):
        self.command, self.output, self.folder = command, output, folder
        lines = [line.strip() for line in output.splitlines() if line.strip()]
        first = next((line for line in lines if "error" in line.lower()), lines[0] if lines else "no output")
        where = f"build folder kept at {folder}"
        if Path(folder).is_dir():
            log = Path(folder) / "build.log"
            log.write_text(f"$ {shlex.join(command)}\n{output}\n")
            where += f"; the command and its whole output are in {log}"
        super().__init__(f"{step} failed: {first} ({where})")


def cache_dir() -> Path:
    """The compiled-kernel cache, <cache root>/kernels (robochaos.paths)."""
    path = cache_root() / "kernels"
    path.mkdir(parents=True, exist_ok=True)
    return path


def _config(name: str) -> str:
    return sysconfig.get_config_var(name) or ""


def family() -> str:
    """The compiler's kind, which picks its flags and command lines: msvc for Microsoft's cl,
    else clang or gcc by what `--version` prints (gcc's flags for any other cc-like compiler)."""
    if Path(_compiler()[0]).stem.lower() == "cl":
        return "msvc"
    return "clang" if "clang" in _compiler_version().lower() else "gcc"


def cflags(kernels_size: int = 0) -> tuple[str, ...]:
    """The compile flags of the compiler's family for kernels of `kernels_size` characters (the
    same numbers bit for bit with each, above)."""
    if family() == "msvc":
        return MSVC_FLAGS
    return (*LARGE_CFLAGS, *_wide_vectors(tuple(_compiler()))) if kernels_size >= LARGE_KERNELS else CFLAGS


@cache
def _wide_vectors(compiler: tuple) -> tuple[str, ...]:
    """WIDE where the compiler's native target has AVX2 (gcc and clang check the processor and
    the operating system's support for it), else (): asked once per process and compiler. A
    machine without it builds without (its own build key), never a module it cannot run."""
    command = [*compiler, "-march=native", "-dM", "-E", "-x", "c", "-"]
    try:
        out = subprocess.run(command, input="", capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.SubprocessError):
        return ()
    return WIDE if out.returncode == 0 and "#define __AVX2__ 1" in out.stdout else ()


def _compiler() -> list[str]:
    """The C compiler: $CC, else the one this Python was built with (sysconfig's CC; on a Windows
    build, whose platform.python_compiler() says MSC, cl, found on PATH as a Developer Command
    Prompt sets it)."""
    default = "cl" if platform.python_compiler().startswith("MSC") else "cc"
    return shlex.split(os.environ.get("CC") or _config("CC") or default)


def _linker() -> list[str]:
    """The shared-object link command: $LDSHARED, else Python's, with its compiler replaced by $CC
    where $CC is set (as setuptools does)."""
    if os.environ.get("LDSHARED"):
        return shlex.split(os.environ["LDSHARED"])
    ldshared = shlex.split(_config("LDSHARED") or "cc -shared")
    configured = shlex.split(_config("CC"))
    if os.environ.get("CC") and ldshared[: len(configured)] == configured:
        ldshared = _compiler() + ldshared[len(configured) :]
    return ldshared


def _pic() -> list[str]:
    return shlex.split(_config("CCSHARED"))


def _extra_flags() -> list[str]:
    """Opt-in flags (for instance -march=native on a homogeneous cluster), part of the hash."""
    return shlex.split(os.environ.get("ROBOCHAOS_CFLAGS", ""))


def _compiler_version() -> str:
    return _version_of(tuple(_compiler()))


@cache
def _version_of(compiler: tuple) -> str:
    """The first line of `compiler --version` (MSVC's cl: the banner it prints on its own), asked
    once per process and compiler (every build key and every sweep description needs it)."""
    msvc = Path(compiler[0]).stem.lower() == "cl"
    command = list(compiler) if msvc else [*compiler, "--version"]
    try:
        out = subprocess.run(command, capture_output=True, text=True, check=not msvc)
    except (OSError, subprocess.CalledProcessError) as exc:
        raise BuildError("finding the C compiler", command, str(exc), "(none)") from None
    lines = [line for line in (out.stderr if msvc else out.stdout).splitlines() if line.strip()]
    return lines[0] if lines else ""


def commands(name: str, suffix: str, kernels_size: int = 0) -> list[tuple[str, list[str]]]:
    """The compile and link steps of module `name` (its C source `name.c`, from kernels of
    `kernels_size` characters), for the family."""
    include = sysconfig.get_paths()["include"]
    if family() == "msvc":
        libs = Path(sys.base_exec_prefix) / "libs"  # python3X.lib, which pyconfig.h asks for
        return [
            (
                "compiling",
                [
                    *_compiler(),
                    "/c",
                    *cflags(kernels_size),
                    *_extra_flags(),
                    f"/I{include}",
                    f"{name}.c",
                    f"/Fo{name}.obj",
                ],
            ),
            (
                "linking",
                [
                    "link",
                    "/nologo",
                    "/DLL",
                    f"{name}.obj",
                    f"/OUT:{name}{suffix}",
                    f"/LIBPATH:{libs}",
                    f"/EXPORT:PyInit_{name}",
                ],
            ),
        ]
    return [
        (
            "compiling",
            [
                *_compiler(),
                *_pic(),
                *cflags(kernels_size),
                *_extra_flags(),
                f"-I{include}",
                "-c",
                f"{name}.c",
                "-o",
                f"{name}.o",
            ],
        ),
        ("linking", [*_linker(), f"{name}.o", "-o", name + suffix, "-lm"]),
    ]


def prelude() -> str:
    """What the build writes before the root finder, the kernels and the engine: the status codes,
    the root finder's buffer size and the integrator's limits (the wrappers' defaults), each from
    its one Python definition."""
    return (
        engine_enum()
        + f"cdef enum:\n    MAX_ROOT_DEGREE = {MAX_DEGREE}\n"
        + f"MAX_NORM = {MAX_NORM!r}\nMAX_STEPS = {MAX_STEPS!r}\ncdef double BUDGET_TIME = {BUDGET_TIME!r}\n"
    )


def engine_digest() -> str:
    """The sha256 of the engine source (runtime/engine/*.pxi, the kernels' helpers) and its prelude."""
    helpers = b"".join(p.read_bytes() for p in HELPERS)
    return hashlib.sha256(engine_source().encode() + helpers + prelude().encode()).hexdigest()


def engine_source(parts=None) -> str:
    """The engine's parts (or other sources compiled after the kernels), in their order."""
    return "".join(Path(p).read_text() for p in (parts or engine_parts()))


def engine_parts() -> list[Path]:
    return [ENGINE_DIR / part for part in ENGINE_PARTS]


def build_key(kernels_text: str, parts=None) -> str:
    import Cython

    h = hashlib.sha256()
    for part in (
        kernels_text,
        prelude(),
        *(p.read_text() for p in HELPERS),
        engine_source(parts),
        DIRECTIVES,
        " ".join(cflags(len(kernels_text))),
        " ".join(_extra_flags()),
        " ".join(_compiler()),
        " ".join(_pic()),
        " ".join(_linker()),
        _compiler_version(),
        Cython.__version__,
        sys.version,
        sysconfig.get_config_var("EXT_SUFFIX") or "",
    ):
        h.update(part.encode() + b"\0")
    return h.hexdigest()


def _system_name(system_dir: Path) -> str:
    manifest = system_dir / "system.json"
    return json.loads(manifest.read_text())["name"] if manifest.is_file() else system_dir.name


def _run(step, command, cwd):
    proc = subprocess.run(command, cwd=cwd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise BuildError(step, command, (proc.stdout + proc.stderr).strip(), cwd)


def build(system_dir, parts=None) -> Path:
    """The path of the compiled module for the kernels in `system_dir`, building it if needed.
    `parts`: the sources compiled after the kernels, the engine's by default (a benchmark's
    baseline compiles its own loop with the same kernels, flags and cache)."""
    system_dir = Path(system_dir)
    parts = [Path(p) for p in (parts or engine_parts())]
    kernels_text = (system_dir / KERNELS).read_text()
    key = build_key(kernels_text, parts)
    tag = "" if parts == engine_parts() else "_" + parts[-1].stem
    # named by the system and the key, not its folder: a user file's folder changes with every
    # edit, its kernels (and so this module) only when the equations do
    name = f"rc_{_system_name(system_dir)}{tag}_{key[:20]}"
    suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    target = cache_dir() / (name + suffix)
    if _verified(target):
        return target
    with exclusive(target.with_name(target.name + ".building")):  # another process building it: wait for it
        if not _verified(target):
            _compile(system_dir, kernels_text, parts, name, target)
    return target


def _compile(system_dir: Path, kernels_text: str, parts: list[Path], name: str, target: Path):
    """Cythonize, compile and link the module `name` in a private folder, then move it into place."""
    suffix = sysconfig.get_config_var("EXT_SUFFIX") or ".so"
    if target.exists():
        why = (
            "does not match its digest (truncated or corrupt)"
            if _digest_path(target).exists()
            else "has no digest beside it"
        )
        print(f"robochaos: the cached module {target.name} {why}; building it again", file=sys.stderr, flush=True)
    print(
        f"robochaos: compiling the kernels of {_system_name(system_dir)} (once; cached in {cache_dir()})",
        file=sys.stderr,
        flush=True,
    )
    folder = Path(tempfile.mkdtemp(prefix=f"build-{name}-", dir=cache_dir()))
    (folder / KERNELS).write_text(kernels_text)
    for part in parts:
        shutil.copyfile(part, folder / part.name)
    for helper in HELPERS:
        shutil.copyfile(helper, folder / helper.name)
    (folder / PRELUDE).write_text(prelude())
    includes = (PRELUDE, *(p.name for p in HELPERS), KERNELS, *(p.name for p in parts))
    (folder / f"{name}.pyx").write_text(DIRECTIVES + "\n" + "".join(f'include "{f}"\n' for f in includes))
    _run("cythonizing", [sys.executable, "-m", "cython", "-3", f"{name}.pyx", "-o", f"{name}.c"], folder)
    for step, command in commands(name, suffix, len(kernels_text)):
        _run(step, command, folder)
    built = folder / (name + suffix)
    digest = folder / "digest"
    digest.write_text(_sha256(built) + "\n")
    os.replace(digest, _digest_path(target))  # the digest first: a module is never trusted without one
    os.replace(built, target)  # atomic: a racing build writes the same bytes
    shutil.rmtree(folder, ignore_errors=True)


def _digest_path(target: Path) -> Path:
    return target.with_name(target.name + ".sha256")


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _verified(target: Path) -> bool:
    """Whether a cached module is there and its bytes match the digest written beside it when it was
    built: a truncated, corrupt or empty file is never loaded (it could crash the process)."""
    try:
        return _digest_path(target).read_text().strip() == _sha256(target)
    except OSError:
        return False


def load(system_dir, parts=None):
    """Build (if needed) and import the kernels of `system_dir` (with `parts`, as `build`), by path."""
    path = build(system_dir, parts)
    if path not in _loaded:
        name = path.name.split(".")[0]
        _loaded[path] = module_from_file(name, path)
    return _loaded[path]
