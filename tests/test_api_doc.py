"""docs/api.md is a worked session: its code blocks run, in order, in one namespace, from the root."""
import re
import subprocess
import sys

from conftest import ROOT


def test_the_api_session_in_the_docs_runs():
    text = (ROOT / "docs" / "api.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert len(blocks) >= 6
    proc = subprocess.run([sys.executable, "-c", "\n".join(blocks)], cwd=ROOT, capture_output=True, text=True,
                          timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
