# SPDX-License-Identifier: BSD-3-Clause
"""quartic.attitude against the mpmath tables of the exact attitude's tests
(tests/data/attitude, made by the scripts beside them), and the frame it promises:
R orthonormal with determinant 1, R (I ω) = |L| e_Z, the quaternion (scalar last) that of
R; the same numbers as `quartic-report attitude` (docs/design.md §3, "The Python module")."""
import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
import quartic

from conftest import assert_same_array, bits, csv_columns, flag_args

DATA = Path(__file__).resolve().parents[1] / "data" / "attitude"


def table(name):
    """The rows of a table, by case: [(I, ω0, [(t, ω, R_mp)])]."""
    with open(DATA / name) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    cases = {}
    for r in rows:
        key = r["case"]
        if key not in cases:
            inertia = [float(r[k]) for k in ("I1", "I2", "I3")]
            omega0 = [float(r[k]) for k in ("w1_0", "w2_0", "w3_0")]
            cases[key] = (inertia, omega0, [])
        R = np.array([[float(r[f"r{i}{j}"]) for j in (1, 2, 3)] for i in (1, 2, 3)])
        w = np.array([float(r[k]) for k in ("w1", "w2", "w3")])
        cases[key][2].append((float(r["t"]), w, R))
    return cases


def rotation_angle(a, b):
    """The angle of aᵀ b, atan2(|axial vector|, (tr - 1)/2) (resolves small angles)."""
    m = a.T @ b
    axial = np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]]) / 2
    return math.atan2(np.linalg.norm(axial), (np.trace(m) - 1) / 2)


# The tolerances of tests/core/test_attitude.cpp for the same tables.
@pytest.mark.parametrize("name,tol", [("attitude_mpmath.csv", 1e-12),
                                      ("separatrix_attitude_mpmath.csv", 1e-13)])
def test_attitude_agrees_with_the_mpmath_tables(name, tol):
    worst_angle = worst_omega = 0.0
    cases = table(name)
    # Bodies only: the tables' moments that break the triangle inequality (no body has
    # them) are refused as spacecraft refuses them.
    bodies = {k: v for k, v in cases.items() if 2 * max(v[0]) <= sum(v[0])}
    assert len(bodies) >= len(cases) - 2
    for case, (inertia, omega0, samples) in bodies.items():
        times = [0.0] + [t for t, _, _ in samples]
        a = quartic.attitude(inertia=inertia, omega=omega0, t=times)
        R0 = a["rotation"][0]  # the table's R_mp(t) carries the body at t to the body at 0
        for k, (t, w, R_mp) in enumerate(samples, start=1):
            worst_angle = max(worst_angle, rotation_angle(a["rotation"][k], R0 @ R_mp))
            worst_omega = max(worst_omega,
                              np.linalg.norm(a["omega"][k] - w) / np.linalg.norm(omega0))
    assert worst_angle < tol
    if "separatrix" in name:
        assert worst_omega < tol


BODIES = {
    "Fig. 2, C1>C3": dict(inertia=[3, 8, 5], omega=[1, 0.1, 0.2]),
    "Fig. 2, C3>C1": dict(inertia=[3, 8, 5], omega=[0.1, 1, 0.2]),
    "user order": dict(inertia=[8, 3, 5], omega=[0.2, 0.3, 1]),
    "symmetric top": dict(inertia=[2, 2, 3], omega=[0.3, 0.1, 1]),
    "steady spin": dict(inertia=[1, 2, 3], omega=[0, 0, 1.5]),
}
TIMES = np.linspace(-30, 60, 181)


def quaternion_matrix(q):
    """The rotation of a unit quaternion x, y, z, w (Hamilton's, scalar last)."""
    x, y, z, w = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


@pytest.mark.parametrize("case", BODIES.items(), ids=lambda c: c[0])
def test_the_frame_is_the_attitude_figures(case):
    _, body = case
    a = quartic.attitude(**body, t=TIMES)
    n = len(TIMES)
    assert a["quaternion"].shape == (n, 4) and a["rotation"].shape == (n, 3, 3)
    assert a["omega"].shape == (n, 3) and np.array_equal(a["t"], TIMES)
    inertia = np.array(body["inertia"], dtype=float)
    L = np.linalg.norm(inertia * np.array(body["omega"], dtype=float))
    for R, q, w in zip(a["rotation"], a["quaternion"], a["omega"]):
        assert np.abs(R.T @ R - np.eye(3)).max() < 1e-14
        assert abs(np.linalg.det(R) - 1) < 1e-14
        assert np.abs(R @ (inertia * w) - [0, 0, L]).max() < 1e-12 * L
        assert abs(np.linalg.norm(q) - 1) < 1e-15 and q[3] >= 0
        assert np.abs(quaternion_matrix(q) - R).max() < 1e-14
    # The body rates are those of spacecraft, bit for bit.
    rates = quartic.spacecraft(**body, t=TIMES, rk4=False)
    assert np.array_equal(a["omega"], rates["w_spectral"])


def test_shapes_follow_t():
    body = BODIES["Fig. 2, C1>C3"]
    one = quartic.attitude(**body, t=2.5)
    assert isinstance(one["t"], np.float64) and one["t"] == 2.5
    assert one["quaternion"].shape == (4,) and one["rotation"].shape == (3, 3)
    assert one["omega"].shape == (3,)
    grid = quartic.attitude(**body, t=TIMES[:6].reshape(2, 3))
    assert grid["quaternion"].shape == (2, 3, 4) and grid["rotation"].shape == (2, 3, 3, 3)
    flat = quartic.attitude(**body, t=TIMES[:6])
    assert np.array_equal(grid["rotation"].reshape(6, 3, 3), flat["rotation"])
    at = quartic.attitude(**body, t=[2.5])
    assert np.array_equal(at["rotation"][0], one["rotation"])
    span = quartic.attitude(**body, t_end=10, samples=5)
    assert np.array_equal(span["t"], [0, 2.5, 5, 7.5, 10])


def test_without_times_the_precession():
    p = quartic.attitude(**BODIES["Fig. 2, C1>C3"])
    assert list(p) == ["L", "reference_axis", "mean_precession_rate", "precession_rate_period"]
    assert bits(p["L"]) == bits(math.hypot(3 * 1, 8 * 0.1, 5 * 0.2))
    top = quartic.attitude(inertia=[2, 2, 3], omega=[0.3, 0.1, 1])
    # A symmetric top precesses uniformly at |L| / I⊥ (Landau & Lifshitz §33).
    assert top["reference_axis"] == 3 and top["precession_rate_period"] == 0
    assert top["mean_precession_rate"] == pytest.approx(top["L"] / 2, rel=1e-15)


@pytest.mark.parametrize("case", BODIES.items(), ids=lambda c: c[0])
def test_attitude_equals_the_command(cli, case):
    _, body = case
    ours = quartic.attitude(**body, t=TIMES)
    theirs = csv_columns(cli("attitude", *flag_args(**body, t=TIMES)).stdout)
    assert_same_array(ours["t"], theirs["t"], "t")
    for k, name in enumerate(("qx", "qy", "qz", "qw")):
        assert_same_array(ours["quaternion"][:, k], theirs[name], name)
    for i in range(3):
        for j in range(3):
            name = f"r{i + 1}{j + 1}"
            assert_same_array(ours["rotation"][:, i, j], theirs[name], name)
        assert_same_array(ours["omega"][:, i], theirs[f"w{i + 1}"], f"w{i + 1}")
    doc = json.loads(cli("attitude", *flag_args(**body)).stdout)
    for key, value in quartic.attitude(**body).items():
        assert bits(float(value)) == bits(float(doc[key])), key


@pytest.mark.parametrize("kwargs,error,message", [
    (dict(omega=[1, 2, 3], t=[1.0]), ValueError, "inertia: required"),
    (dict(inertia=[1, 2, 4], omega=[1, 1, 1], t=[1.0]), ValueError,
     "inertia: expected moments a body can have (each at most the sum of the other two), got "
     "[1, 2, 4]: I3 = 4 > I1 + I2 = 3"),
    (dict(inertia=[1, 2, 3], omega=[0, 0, 0], t=[1.0]), ValueError,
     "omega: expected a nonzero angular velocity, got [0, 0, 0] (a body at rest)"),
    (dict(inertia=[1, 2, 3], omega=[1, 1, 1], t=[math.nan]), ValueError,
     "t: expected finite numbers, got nan (item 1)"),
    (dict(inertia=[1, 2, 3], omega=[1, 1, 1], t="1.0"), TypeError,
     "t: expected real numbers, got str"),
    (dict(inertia=[1, 2, 3], omega=[1, None, 1]), TypeError,
     "omega: expected real numbers, got list of dtype object"),
    (dict(inertia=[1, 2, 3], omega="1,1,1"), TypeError, "omega: expected real numbers, got str"),
    (dict(inertia=[1, 2, 3], omega=[1, 1, 1], t=[1.0], dt=0.1), TypeError, None),
    # What the core refuses about a body the arguments allow: its modulus overflows.
    (dict(inertia=[3e200, 2e200, 1e200], omega=[1e200, 1, 1]), ValueError,
     "inertia, omega: quartic::core::complete_K: needs 0 <= k^2 and k'^2 <= 1, both finite; "
     "got k^2 = inf and k'^2 = -inf"),
])
def test_bad_arguments_name_the_keyword(kwargs, error, message):
    with pytest.raises(error) as raised:
        quartic.attitude(**kwargs)
    if message:
        assert str(raised.value) == message


def test_the_command_refuses_what_the_module_refuses(cli):
    """Exit status 2, one line naming the flag, nothing on stdout."""
    for args, message in [
        (["--inertia", "1,2,4", "--omega", "1,1,1", "--t", "1"],
         "--inertia: expected moments a body can have"),
        (["--inertia", "1,2,3", "--omega", "0,0,0"], "--omega: expected a nonzero angular velocity"),
        (["--omega", "1,2,3", "--t", "1"], "--inertia: required"),
        (["--inertia", "1,2,3", "--omega", "1,1,1", "--t-end", "2"], "--samples: required with"),
    ]:
        r = cli("attitude", *args, check=False)
        assert r.returncode == 2 and r.stdout == "" and r.stderr.count("\n") == 1, r.stderr
        assert r.stderr.startswith(f"quartic-report attitude: {message}"), r.stderr
