# SPDX-License-Identifier: BSD-3-Clause
"""Importing quartic sanitizes the environment as the command's main does (docs/design.md
§1, "The environment"): under variables that crashed Mesa or hung Pango, a 3D figure
written from Python is the command's, byte for byte, in a fresh interpreter."""
import os
import subprocess
import sys

import pytest

POLHODES = """kind: polhodes
title: Polhodes
size: [3, 2]
dpi: 60
moments: [8, 5, 3]
count: 3
bodies:
  - {T: 16}
views:
  - {azimuth: 35, elevation: 25}
samples: 50
"""


@pytest.mark.parametrize("assignment", ["MESA_GLSL_VERSION_OVERRIDE=120",
                                        "PANGOCAIRO_BACKEND=bogus", "GALLIUM_DRIVER=softpipe"])
def test_import_sanitizes_the_environment(cli, tmp_path, assignment):
    experiment = tmp_path / "p.yaml"
    experiment.write_text(POLHODES)
    cli("run", experiment, "-o", tmp_path / "cli", "--quiet", "--format", "png")
    name, value = assignment.split("=", 1)
    script = "import quartic, sys; quartic.run(sys.argv[1], sys.argv[2], 'png')"
    r = subprocess.run([sys.executable, "-c", script, str(experiment), str(tmp_path / "py")],
                       env={**os.environ, name: value}, capture_output=True, timeout=120)
    assert r.returncode == 0, r.stderr[:2000]
    assert r.stderr == b""
    assert (tmp_path / "py" / "p.png").read_bytes() == (tmp_path / "cli" / "p.png").read_bytes()
