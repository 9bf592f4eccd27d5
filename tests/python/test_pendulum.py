# SPDX-License-Identifier: BSD-3-Clause
"""quartic.pendulum against the mpmath table of the core's tests
(tests/data/pendulum/pendulum.csv, make_pendulum_table.py), the lemniscatic closed form,
the same numbers as `quartic-report pendulum` (docs/design.md §3, "The Python module"),
and its refusals by keyword."""
import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
import quartic

from conftest import assert_same_array, assert_same_json, csv_columns, flag_args

TABLE = Path(__file__).resolve().parents[1] / "data" / "pendulum" / "pendulum.csv"


def rows():
    with open(TABLE) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def test_canonical_motions_match_mpmath():
    cases = {}
    for r in rows():
        if r["start"] == "energy":
            cases.setdefault((r["omega0"], r["energy"]), []).append(r)
    assert len(cases) == 26
    for (w, E), rs in cases.items():
        t = np.array([float(r["t"]) for r in rs])
        out = quartic.pendulum(omega0=float(w), energy=float(E), t=t, rk4=False)
        p = quartic.pendulum(omega0=float(w), energy=float(E))
        assert p["regime"] == rs[0]["regime"]
        theta = np.array([float(r["theta"]) for r in rs])
        dtheta = np.array([float(r["dtheta"]) for r in rs])
        scale_a = p["theta_max"] if p["regime"] == "libration" else max(math.pi, np.abs(theta).max())
        scale_v = np.abs(dtheta).max()
        assert np.abs(out["theta"] - theta).max() <= 1e-13 * scale_a, (w, E)
        assert np.abs(out["dtheta"] - dtheta).max() <= 1e-13 * scale_v, (w, E)
        assert math.isnan(out["dt"]) and np.isnan(out["theta_rk4"]).all()


def test_lemniscatic_lines():
    K = math.gamma(0.25) ** 2 / (4 * math.sqrt(math.pi))  # K(1/sqrt 2), DLMF 19.20.2
    p = quartic.pendulum(omega0=1.0, energy=1.0)
    assert p["T"] == pytest.approx(4 * K, rel=1e-15)
    w0 = 2 * math.pi / p["T"]
    for h in p["rate_harmonics"][:5]:
        assert h["kind"] == "cos" and h["n"] % 2 == 1
        assert h["coefficient"] == pytest.approx(4 * w0 / math.cosh(h["n"] * math.pi / 2), rel=1e-14)
    r = quartic.pendulum(omega0=1.0, energy=4.0)
    assert r["regime"] == "rotation" and r["T"] == 2 * r["period"]
    assert [h["n"] for h in r["rate_harmonics"][:3]] == [2, 4, 6]
    assert r["angle_harmonics"] == []
    s = quartic.pendulum(omega0=1.0, energy=2.0)
    assert s["regime"] == "separatrix" and math.isinf(s["T"]) and s["rate_harmonics"] == []


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(omega0=1.5, energy=2.0),
        dict(omega0=2.0, theta0=1.0, dtheta0=5.0, tol=1e-8),
        dict(omega0=1.0, theta0=0.3, dtheta0=-0.2, t_end=7.0, samples=9),
        dict(omega0=1.0, energy=2.0, t=[-1.0, 0.0, 2.5], dt=0.001),
    ],
)
def test_same_numbers_as_the_command(cli, kwargs):
    ours = quartic.pendulum(**kwargs)
    out = cli("pendulum", *flag_args(**kwargs), "--quiet").stdout
    if "t" in kwargs or "t_end" in kwargs:
        theirs = csv_columns(out)
        for key in ("t", "theta", "dtheta", "theta_rk4", "dtheta_rk4"):
            assert_same_array(ours[key], theirs[key], key)
    else:
        assert_same_json(ours, json.loads(out, parse_int=float))


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(energy=1.0), "omega0: required"),
        (dict(omega0=0.0, energy=1.0), "omega0: expected a number > 0"),
        (dict(omega0=1.0, energy=-1.0), "energy: expected a number >= 0"),
        (dict(omega0=1.0, theta0=0.1), "dtheta0: required with theta0"),
        (dict(omega0=1.0, energy=1.0, dtheta0=0.1), "dtheta0: cannot be combined with energy"),
        (dict(omega0=1.0, energy=1.0, t=[1.0], dt=-1.0), "dt:"),
    ],
)
def test_refusals_name_the_keyword(kwargs, message):
    with pytest.raises(ValueError, match=message):
        quartic.pendulum(**kwargs)
