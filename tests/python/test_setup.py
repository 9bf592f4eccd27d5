# SPDX-License-Identifier: BSD-3-Clause
"""setup.py configures the project's CMake with the project's own switches (docs/design.md
§3, "The Python module", pip and wheels): every -DNAME it passes is CMake's own
(CMAKE_*, Python3_*) or a cache variable the project declares, and the tests and the
benchmarks are off, so that pip needs neither Catch2 nor Google Benchmark."""
import ast
import re
from pathlib import Path

SOURCE = Path(__file__).resolve().parents[2]


def configure_definitions():
    """NAME -> VALUE of each "-DNAME=VALUE" string in setup.py (f-strings included)."""
    found = {}
    for node in ast.walk(ast.parse((SOURCE / "setup.py").read_text())):
        if isinstance(node, ast.JoinedStr):
            text = "".join(v.value for v in node.values if isinstance(v, ast.Constant))
        elif isinstance(node, ast.Constant) and isinstance(node.value, str):
            text = node.value
        else:
            continue
        if m := re.fullmatch(r"-D([A-Za-z0-9_]+)=(.*)", text, re.S):
            found.setdefault(m.group(1), m.group(2))
    return found


def declared_cache_variables():
    names = set()
    for path in [*SOURCE.glob("**/CMakeLists.txt"), *SOURCE.glob("cmake/*.cmake")]:
        if "build" in path.relative_to(SOURCE).parts[0]:
            continue
        text = path.read_text()
        names.update(re.findall(r"\boption\(\s*([A-Za-z0-9_]+)", text))
        names.update(re.findall(r"\bset\(\s*([A-Za-z0-9_]+)[^)]*\bCACHE\b", text))
    return names


def test_every_switch_is_one_the_project_reads():
    definitions = configure_definitions()
    assert definitions, "no -D in setup.py"
    declared = declared_cache_variables()
    unknown = [n for n in definitions
               if not n.startswith(("CMAKE_", "Python3_")) and n not in declared]
    assert unknown == []


def test_no_tests_and_no_benchmarks():
    definitions = configure_definitions()
    assert definitions.get("QUARTIC_BUILD_TESTS") == "OFF"
    assert definitions.get("QUARTIC_BUILD_BENCHMARKS") == "OFF"
