# SPDX-License-Identifier: BSD-3-Clause
"""pip and build make the module from a copy of the source, offline, with Debian's
setuptools, wheel and build (pyproject.toml, setup.py; docs/design.md §3, "The Python
module"): `pip install --no-build-isolation --target` and `python -m build --no-isolation
--wheel` both work, and the module imported from the target, in another directory, gives the
command's numbers, finds its 3D module beside it and passes mypy --strict on the notebook.
Slow (a build of its own): ctest label `slow`."""
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from conftest import assert_same_array, csv_columns

SOURCE = Path(__file__).resolve().parents[2]
WORK = Path(os.environ.get("QUARTIC_WHEEL_WORK", ""))
pytestmark = pytest.mark.skipif(not os.environ.get("QUARTIC_WHEEL_WORK"),
                                reason="QUARTIC_WHEEL_WORK not set (ctest sets it)")


def copy_of_the_source(target):
    """The files git knows (tracked, or new and not ignored): what a clean clone holds,
    with the work tree's changes."""
    listed = subprocess.run(
        ["git", "-C", SOURCE, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        capture_output=True, check=True).stdout.decode().split("\0")
    for name in filter(None, listed):
        source = SOURCE / name
        if source.is_file():
            (target / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target / name)


@pytest.fixture(scope="module")
def built():
    """The copy (kept between runs, under the build tree, so that ccache serves its
    compiles), installed into a fresh target and made into a wheel."""
    src, target, wheels = WORK / "src", WORK / "target", WORK / "wheels"
    for d in (target, wheels):
        shutil.rmtree(d, ignore_errors=True)
    src.mkdir(parents=True, exist_ok=True)
    copy_of_the_source(src)
    env = dict(os.environ, PIP_NO_INDEX="1")  # offline: no index may be asked
    env.pop("PYTHONPATH", None)
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-build-isolation", "--no-deps",
                    "--target", target, src], check=True, env=env)
    subprocess.run([sys.executable, "-m", "build", "--no-isolation", "--wheel", "--outdir",
                    wheels, src], check=True, env=env)
    return target, wheels


def run_installed(target, code, cwd):
    env = {k: v for k, v in os.environ.items() if not k.startswith("QUARTIC_RENDER3D")}
    env["PYTHONPATH"] = str(target)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=cwd, env=env)


def test_the_wheel_holds_the_module_its_stub_and_its_modules(built):
    _, wheels = built
    (wheel,) = wheels.glob("quartic-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert any(n.startswith("quartic.cpython-") and n.endswith(".so") for n in names), names
    assert "quartic-stubs/__init__.pyi" in names
    assert "quartic.libs/quartic-report/quartic_render3d_gl.so" in names, names


def test_the_installed_module_outside_the_tree(built, tmp_path, cli):
    target, _ = built
    (tmp_path / "a.yaml").write_text(
        cli("new", "attitude").stdout.replace("\ndpi: 150", "\ndpi: 30")
        .replace("size: [10, 4.5]", "size: [4, 2]"))
    code = """
import quartic, numpy as np
assert quartic.__file__.startswith(%r), quartic.__file__
print(quartic.__version__)
q = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=np.linspace(0, 10, 11))
np.save("q.npy", np.stack([q["t"], q["q_spectral"], q["q_rk4"]]))
open("a.png", "wb").write(quartic.figure("a.yaml").png())
maps = open("/proc/self/maps").read()
print([line.split()[-1] for line in maps.splitlines() if "quartic_render3d_gl" in line][0])
""" % str(target)
    r = run_installed(target, code, tmp_path)
    assert r.returncode == 0, r.stderr
    version, module = r.stdout.split()
    assert version == cli("--version").stdout.split()[-1]
    assert module == str(target / "quartic.libs" / "quartic-report" / "quartic_render3d_gl.so")
    import numpy as np
    t, q_spectral, q_rk4 = np.load(tmp_path / "q.npy")
    theirs = csv_columns(cli("solve", "--quiet", "--sigma", "1", "--gamma", "1", "--epsilon",
                             "0.5", "--t-end", "10", "--samples", "11").stdout)
    for name, ours in (("t", t), ("q_spectral", q_spectral), ("q_rk4", q_rk4)):
        assert_same_array(ours, theirs[name], name)
    cli("run", tmp_path / "a.yaml", "-o", tmp_path / "out", "--format", "png", "--quiet")
    assert (tmp_path / "a.png").read_bytes() == (tmp_path / "out" / "a.png").read_bytes()


def test_mypy_strict_with_the_installed_stub(built, tmp_path):
    target, _ = built
    env = dict(os.environ, PYTHONPATH=str(target))
    r = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--config-file",
                        SOURCE / "pyproject.toml", "--cache-dir", tmp_path / "cache",
                        SOURCE / "examples" / "python" / "notebook.py"],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
