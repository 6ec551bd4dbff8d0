"""docs/python.md: its worked example (every ```python block, in order) runs and draws its
figures (matplotlib's Agg backend), in a scratch folder that sees the bundled examples."""
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT, EXAMPLES


def test_worked_example_runs(tmp_path):
    pytest.importorskip("matplotlib")
    text = (ROOT / "docs" / "python.md").read_text(encoding="utf-8")
    blocks = re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)
    assert blocks, "docs/python.md has no python block"
    (tmp_path / "examples").symlink_to(EXAMPLES)
    (tmp_path / "example.py").write_text("\n".join(blocks), encoding="utf-8")
    import hyperbubble
    pkg_parent = os.path.dirname(os.path.dirname(os.path.abspath(hyperbubble.__file__)))
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=pkg_parent)
    p = subprocess.run([sys.executable, "example.py"], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=240)
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith("ok ")
    for png in ("radius.png", "map.png"):
        assert (tmp_path / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
