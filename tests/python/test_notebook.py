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


ROOT = Path(__file__).resolve().parents[2]
STUB = ROOT / "python" / "quartic-stubs" / "__init__.pyi"


def mypy(tmp_path, *files):
    """mypy --strict with the project's configuration (pyproject.toml), the module's stub
    package found beside it on PYTHONPATH."""
    return subprocess.run(
        [sys.executable, "-m", "mypy", "--strict", "--config-file", ROOT / "pyproject.toml",
         "--cache-dir", tmp_path / "mypy-cache", *files],
        capture_output=True, text=True)


def test_mypy_strict_accepts_the_notebook(tmp_path):
    r = mypy(tmp_path, NOTEBOOK)
    assert r.returncode == 0, r.stdout + r.stderr


def test_the_stub_has_real_types(tmp_path):
    """Wrong uses are refused, and a scalar t gives scalars, an array t arrays."""
    wrong = tmp_path / "wrong.py"
    wrong.write_text(
        "import quartic\n"
        "quartic.solve(sigma=1, gamma=1, epsilon='0.5', t=1.0)\n"
        "x: str = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=[1.0])['dt']\n"
        "quartic.attitude(inertia=[3, 8, 5], omega=[1, 0.1, 0.2], t=1.0)['quaternion'].shape[9] + 'a'\n"
        "quartic.figure(3)\n")
    r = mypy(tmp_path, wrong)
    lines = [line for line in r.stdout.splitlines() if ": error:" in line]
    assert [line.split(":")[1] for line in lines] == ["2", "3", "4", "5"], r.stdout
    right = tmp_path / "right.py"
    right.write_text(
        "from typing import Any\nimport numpy as np\nimport quartic\n"
        "s: np.float64 = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=1.0)['q_spectral']\n"
        "a: np.ndarray[Any, np.dtype[np.float64]] = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=np.ones(3))['q_spectral']\n"
        "b: str = quartic.spacecraft(inertia=[3, 8, 5], omega=[1, 0.1, 0.2])['branch']\n"
        "f: bytes = quartic.figure('a.yaml')._repr_png_()\n"
        "v: str = quartic.__version__\n")
    r = mypy(tmp_path, right)
    assert r.returncode == 0, r.stdout + r.stderr


def test_the_stub_names_the_module_s_functions_and_keywords():
    """Each function of the stub takes the keywords of the module's own signature (its
    docstring's first line, from pybind11), and the module has no public name it lacks."""
    import ast

    import quartic

    tree = ast.parse(STUB.read_text())
    stub = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            a = node.args
            stub.setdefault(node.name, set()).update(
                x.arg for x in a.posonlyargs + a.args + a.kwonlyargs)
        elif isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
            stub[node.name] = None
    public = {n for n in dir(quartic) if not n.startswith("_")}
    assert public == set(stub), public ^ set(stub)
    for name, keywords in stub.items():
        if keywords is None:
            continue
        head = getattr(quartic, name).__doc__.splitlines()[0]
        given = head[head.index("(") + 1:head.rindex(")")]
        names = {p.split(":")[0].strip() for p in given.split(",")} - {"*"}
        assert names == keywords, name
