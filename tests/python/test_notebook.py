# SPDX-License-Identifier: BSD-3-Clause
"""examples/python/notebook.py runs and writes its PNG (docs/design.md §3, "The Python
module")."""
import subprocess
import sys
from pathlib import Path

NOTEBOOK = Path(__file__).resolve().parents[2] / "examples" / "python" / "notebook.py"


def test_the_notebook_writes_its_figure(tmp_path):
    r = subprocess.run([sys.executable, NOTEBOOK, tmp_path], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "regime even_dc" in r.stdout
    png = tmp_path / "quartic-notebook.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
