# SPDX-License-Identifier: BSD-3-Clause
"""Shared helpers of the Python module's tests (docs/design.md §3, "The Python module").

The module is imported from PYTHONPATH (the build's python/ directory) and the command
from QUARTIC_REPORT_BIN, both set by the ctest registration (tests/python/CMakeLists.txt).
"""
import math
import os
import struct
import subprocess

import numpy as np
import pytest

QUARTIC_REPORT = os.environ["QUARTIC_REPORT_BIN"]


class Cli:
    """quartic-report run as a child process."""

    def __call__(self, *args, check=True):
        r = subprocess.run([QUARTIC_REPORT, *map(str, args)], capture_output=True, text=True)
        if check and r.returncode != 0:
            raise AssertionError(f"quartic-report {args} exited {r.returncode}: {r.stderr}")
        return r


@pytest.fixture
def cli():
    return Cli()


def flag_args(**kwargs):
    """The command's flags for the module's keyword arguments, each value as its text
    (str(), whose float round-trips: the double the module is given; a list's items
    joined by ','; an array's items in C order each by repr())."""
    args = []
    for name, value in kwargs.items():
        if isinstance(value, np.ndarray):
            text = ",".join(repr(float(x)) for x in value.ravel())
        elif isinstance(value, (list, tuple)):
            text = ",".join(str(x) for x in value)
        else:
            text = str(value)
        args += ["--" + name.replace("_", "-"), text]
    return args


def bits(x):
    """The 64 bits of a float: equal bits, equal numbers (-0.0 and 0.0 differ)."""
    return struct.pack("<d", x)


def assert_same_json(ours, theirs, where="$"):
    """ours (the module's dict) equals theirs (the command's JSON read with every number
    a float) key for key and bit for bit; where the JSON has null (a number infinite or
    not applying), ours is inf or nan, never None."""
    if isinstance(theirs, dict):
        assert isinstance(ours, dict), where
        assert list(ours) == list(theirs), where
        for key in theirs:
            assert_same_json(ours[key], theirs[key], f"{where}.{key}")
    elif isinstance(theirs, list):
        assert isinstance(ours, list) and len(ours) == len(theirs), where
        for i, (a, b) in enumerate(zip(ours, theirs)):
            assert_same_json(a, b, f"{where}[{i}]")
    elif isinstance(theirs, float):
        assert isinstance(ours, (int, float)) and not isinstance(ours, bool), where
        assert bits(float(ours)) == bits(theirs), f"{where}: {ours!r} vs {theirs!r}"
    elif theirs is None:
        assert isinstance(ours, float) and not math.isfinite(ours), f"{where}: {ours!r}"
    else:
        assert ours == theirs, where


def csv_columns(text):
    """The command's CSV as {header: float64 array}, an empty cell NaN."""
    lines = text.splitlines()
    header = lines[0].split(",")
    rows = [[float(c) if c else math.nan for c in line.split(",")] for line in lines[1:]]
    return {h: np.array([r[i] for r in rows]) for i, h in enumerate(header)}


def assert_same_array(ours, theirs, what):
    """Bit for bit, NaN where the other is NaN (an empty CSV cell)."""
    ours = np.asarray(ours, dtype=np.float64).ravel()
    assert ours.shape == theirs.shape, what
    for i, (a, b) in enumerate(zip(ours, theirs)):
        if math.isnan(b):
            assert math.isnan(a), f"{what}[{i}]: {a!r} vs an empty cell"
        else:
            assert bits(a) == bits(b), f"{what}[{i}]: {a!r} vs {b!r}"
