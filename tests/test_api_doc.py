"""docs/api.md is a worked session: its code blocks run, in order, in one namespace, from the root;
the API's docstring examples run too."""

import doctest
import re
import subprocess
import sys

from conftest import ROOT

from robochaos import api


def test_the_api_docstring_examples_run(monkeypatch):
    monkeypatch.chdir(ROOT)
    result = doctest.testmod(api, optionflags=doctest.ELLIPSIS)
    assert result.attempted >= 4 and result.failed == 0


def test_the_api_session_in_the_docs_runs():
    text = (ROOT / "docs" / "api.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert len(blocks) >= 6
    proc = subprocess.run(
        [sys.executable, "-c", "\n".join(blocks)], cwd=ROOT, capture_output=True, text=True, timeout=600
    )
    assert proc.returncode == 0, proc.stderr[-3000:]


def test_every_public_call_is_annotated():
    """Each function robochaos exports has a type on every parameter and on its return."""
    import inspect

    import robochaos

    for name in robochaos.__all__:
        fn = getattr(robochaos, name)
        if not inspect.isfunction(fn):
            continue
        sig = inspect.signature(fn)
        bare = [p.name for p in sig.parameters.values() if p.annotation is inspect.Parameter.empty]
        assert not bare and sig.return_annotation is not inspect.Signature.empty, (name, bare)


def test_the_architecture_pages_method_example_runs():
    """docs/architecture.md's worked method: registered, mapped, and its values the closed form."""
    text = (ROOT / "docs" / "architecture.md").read_text()
    (block,) = [b for b in re.findall(r"```python\n(.*?)```", text, flags=re.S) if "register_method" in b]
    check = (
        "\nfor kp, v in zip((10, 20), ds.speed_value.values):\n"
        "    m = robochaos.load('pd'); c = m.constants({'Kp': kp}); y = m.start('desired', c)\n"
        "    assert abs(v - 2 * np.linalg.norm(m.kernels.rhs(0.0, y, c))) < 1e-12 * v\n"
        "print('ok')\n"
    )
    proc = subprocess.run([sys.executable, "-c", block + check], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0 and proc.stdout.strip() == "ok", proc.stderr[-3000:]
