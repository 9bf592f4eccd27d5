# SPDX-License-Identifier: BSD-3-Clause
"""The setuptools side of pyproject.toml (docs/design.md §3, "The Python module"): the
extension quartic is built by the project's CMake, as `make` builds it, into a build tree
of its own (build-python/), and the wheel holds the module, its stub package
quartic-stubs (PEP 561) and the 3D and MP4 modules it loads, in quartic.libs/ beside it
(QUARTIC_MODULE_DIR_FROM_PYTHON). The version is the CMake project's."""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
BUILD_BASE = "build-python"  # not build/: that is the CMake build of `make`
LIBS = "quartic.libs"  # the loaded modules, in a directory that is not a package


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    found = re.search(r"project\(quartic-report\s+VERSION\s+([0-9.]+)", text)
    if not found:
        sys.exit("setup.py: no project(quartic-report VERSION X.Y.Z) in CMakeLists.txt")
    return found.group(1)


class BuildWithCMake(build_ext):
    """Configures and builds the target quartic_python (and so the modules it loads) in
    BUILD_BASE/cmake, then copies what wheel-files.txt names into the build."""

    def build_extension(self, ext):
        tree = ROOT / BUILD_BASE / "cmake"
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(tree),
            "-DCMAKE_BUILD_TYPE=Release",
            # The project's switches (CMakeLists.txt): pip needs neither Catch2 nor
            # Google Benchmark.
            "-DQUARTIC_BUILD_TESTS=OFF",
            "-DQUARTIC_BUILD_BENCHMARKS=OFF",
            f"-DPython3_EXECUTABLE={sys.executable}",
            # Installed layout: the modules under LIBS, relative to the Python module.
            "-DQUARTIC_PYTHON_INSTALL_DIR=site",
            f"-DCMAKE_INSTALL_LIBDIR=site/{LIBS}",
        ]
        if shutil.which("ccache"):
            configure += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache",
                          "-DCMAKE_C_COMPILER_LAUNCHER=ccache"]
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", str(tree), "--target", "quartic_python", "-j", jobs],
                       check=True)
        module, *loaded = (tree / "python" / "wheel-files.txt").read_text().split()
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(module, target)
        libs = target.parent / LIBS / "quartic-report"
        libs.mkdir(parents=True, exist_ok=True)
        for path in loaded:
            shutil.copyfile(path, libs / Path(path).name)
        stubs = target.parent / "quartic-stubs"
        stubs.mkdir(exist_ok=True)
        shutil.copyfile(ROOT / "python" / "quartic-stubs" / "__init__.pyi", stubs / "__init__.pyi")


(ROOT / BUILD_BASE).mkdir(exist_ok=True)
setup(
    version=project_version(),
    ext_modules=[Extension("quartic", sources=[])],
    cmdclass={"build_ext": BuildWithCMake},
    options={"build": {"build_base": BUILD_BASE}, "egg_info": {"egg_base": BUILD_BASE}},
    zip_safe=False,
)
