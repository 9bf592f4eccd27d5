# SPDX-License-Identifier: BSD-3-Clause
"""The module's numbers equal the command's bit for bit (docs/design.md §3, "The Python
module"): params against the JSON of `quartic-report params`, solve and spacecraft
against their CSV read with float() (17 significant digits: the same double back)."""
import json
import math

import numpy as np
import pytest
import quartic

from conftest import assert_same_array, assert_same_json, bits, csv_columns, flag_args

# The paper's archetypes (docs/design.md §2, "Regimes") and the physical form, bound and
# not, beside and on the separatrices.
EQUATIONS = {
    "harmonic (0,+1)": dict(sigma=0, gamma=1, epsilon=0.5),
    "odd (+1,+1)": dict(sigma=1, gamma=1, epsilon=0.5),
    "pure quartic (+1,0)": dict(sigma=1, gamma=0, epsilon=0.5),
    "even_dc, inside one well": dict(sigma=1, gamma=-1, epsilon=-0.25),
    "over the barrier": dict(sigma=1, gamma=-1, epsilon=0.25),
    "just inside the separatrix": dict(sigma=1, gamma=-1, epsilon=-1e-9),
    "just over the separatrix": dict(sigma=1, gamma=-1, epsilon=1e-9),
    "between the barriers (-1,+1)": dict(sigma=-1, gamma=1, epsilon=0.25),
    "near the (-1,+1) separatrix": dict(sigma=-1, gamma=1, epsilon=0.4999999),
    "hardening, physical": dict(c4=0.3, c2=2.1, energy=1.7),
    "softening, physical": dict(c4=-0.3, c2=2, energy=1),
    "double well, physical": dict(c4=0.25, c2=-1, energy=-0.5),
}
# params only: no motion to solve, or none with a discrete series.
STATES = {
    "the (+1,-1) separatrix": dict(sigma=1, gamma=-1, epsilon=0),
    "well bottom": dict(sigma=1, gamma=-1, epsilon=-0.5),
    "unbound": dict(sigma=-1, gamma=-1, epsilon=1),
    "coarse tolerance": dict(sigma=1, gamma=-1, epsilon=0.25, tol=1e-6),
}
TIMES = np.array([0.0, 0.1, 1.0, np.pi, 7.25, -2.5, 33.0])


def command_json(cli, *args):
    return json.loads(cli(*args).stdout, parse_int=float)


@pytest.mark.parametrize("case", {**EQUATIONS, **STATES}.items(), ids=lambda c: c[0])
def test_params_equal_the_command(cli, case):
    _, kwargs = case
    assert_same_json(quartic.params(**kwargs), command_json(cli, "params", *flag_args(**kwargs)))


def check_solution(cli, ours, **kwargs):
    theirs = csv_columns(cli("solve", "--quiet", *flag_args(**kwargs)).stdout)
    for column in ("t", "q_spectral", "q_rk4"):
        assert_same_array(ours[column], theirs[column], column)


@pytest.mark.parametrize("case", EQUATIONS.items(), ids=lambda c: c[0])
def test_solve_equals_the_command(cli, case):
    _, kwargs = case
    ours = quartic.solve(**kwargs, t=TIMES)
    assert ours["q_spectral"].shape == TIMES.shape
    check_solution(cli, ours, **kwargs, t=TIMES)


@pytest.mark.parametrize(
    "kwargs",
    [
        dict(c4=0.3, c2=-2.1, x0=1, v0=0.5, t_end=10, samples=5),  # from a state
        dict(c4=1, c2=0, x0=1e-200, v0=0, t_end=3, samples=4),  # x0⁴ underflows
        dict(sigma=1, gamma=-1, epsilon=-0.25, t_end=-4, samples=9, dt=0.01),
        # the (-1,+1) tanh: RK4 leaves over the barrier, its cells empty (NaN) from there
        dict(c4=-1, c2=2, energy=1, t_end=15, samples=7),
    ],
)
def test_solve_from_flags_equals_the_command(cli, kwargs):
    check_solution(cli, quartic.solve(**kwargs), **kwargs)


def test_solve_keeps_the_shape_of_t():
    t = TIMES[:6].reshape(2, 3)
    ours = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=t)
    flat = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=t.ravel())
    assert ours["q_spectral"].shape == (2, 3)
    assert np.array_equal(ours["q_spectral"].ravel(), flat["q_spectral"])


def test_solve_marks_where_rk4_left():
    ours = quartic.solve(c4=-1, c2=2, energy=1, t_end=15, samples=7)
    assert math.isfinite(ours["left_forward"]) and math.isnan(ours["left_backward"])
    gone = ours["t"] >= ours["left_forward"]
    assert gone.any() and np.isnan(ours["q_rk4"][gone]).all()
    assert not np.isnan(ours["q_rk4"][~gone]).any()


# Fig. 2's body (C1 > C3 and C3 > C1 by the spin axis) and a symmetric top.
BODIES = {
    "Fig. 2, C1>C3": dict(inertia=[3, 8, 5], omega=[1, 0.1, 0.2]),
    "Fig. 2, C3>C1": dict(inertia=[3, 8, 5], omega=[0.1, 1, 0.2]),
    "user order": dict(inertia=[8, 3, 5], omega=[0.2, 0.3, 1]),
    "symmetric top": dict(inertia=[2, 2, 3], omega=[0.3, 0.1, 1]),
}


def test_bodies_take_both_branches():
    branches = {quartic.spacecraft(**b)["branch"] for b in BODIES.values()}
    assert {"C1>C3", "C3>C1"} <= branches


@pytest.mark.parametrize("case", BODIES.items(), ids=lambda c: c[0])
def test_spacecraft_equals_the_command(cli, case):
    _, kwargs = case
    assert_same_json(
        quartic.spacecraft(**kwargs), command_json(cli, "spacecraft", *flag_args(**kwargs))
    )
    ours = quartic.spacecraft(**kwargs, t=TIMES)
    assert ours["w_spectral"].shape == TIMES.shape + (3,)
    theirs = csv_columns(cli("spacecraft", "--quiet", *flag_args(**kwargs, t=TIMES)).stdout)
    assert_same_array(ours["t"], theirs["t"], "t")
    for axis in range(3):
        for kind in ("spectral", "rk4"):
            name = f"w{axis + 1}_{kind}"
            assert_same_array(ours[f"w_{kind}"][:, axis], theirs[name], name)


def test_numpy_scalars_sequences_and_arrays_are_the_same_numbers():
    """A float, an int, a numpy scalar; a list, a tuple, an array: the same doubles."""
    plain = quartic.params(sigma=1, gamma=-1, epsilon=-0.25)
    assert_same_json(
        quartic.params(sigma=np.int64(1), gamma=np.float32(-1), epsilon=np.float64(-0.25)), plain)
    assert_same_json(quartic.params(sigma=1.0, gamma=-1, epsilon=np.array(-0.25)), plain)
    times = TIMES.tolist()
    array = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=TIMES)
    for t in (times, tuple(times)):
        ours = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=t)
        for column in ("t", "q_spectral", "q_rk4"):
            assert_same_array(ours[column], array[column], column)
    single = TIMES.astype(np.float32)  # widened exactly to the doubles of its values
    ours = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=single)
    wide = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=single.astype(np.float64))
    assert_same_array(ours["q_spectral"], wide["q_spectral"], "q_spectral")
    one = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=np.pi)
    for column in ("t", "q_spectral", "q_rk4"):  # a scalar t gives scalars
        assert isinstance(one[column], np.float64), column
        assert bits(one[column]) == bits(array[column][3]), column
    zero_d = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=np.array(np.pi))
    assert isinstance(zero_d["q_spectral"], np.float64)
    rates = quartic.spacecraft(inertia=[3, 8, 5], omega=[1, 0.1, 0.2], t=1.0)
    assert isinstance(rates["t"], np.float64) and rates["w_spectral"].shape == (3,)
    body = quartic.spacecraft(inertia=[3, 8, 5], omega=[1, 0.1, 0.2], t=[1.0, 2.0])
    other = quartic.spacecraft(inertia=np.array([3, 8, 5]), omega=(1, np.float64(0.1), 0.2),
                               t=np.array([1, 2]))
    for column in ("w_spectral", "w_rk4"):
        assert_same_array(other[column], body[column].ravel(), column)


def test_infinite_is_inf_and_not_applying_is_nan():
    """Never None in a numeric field: T and period are inf on the separatrix (the motion
    takes forever to reach the barrier top), tau_star inf for the harmonic archetype (its
    image never blows up), and with no motion (unbound) every spectral field is nan."""
    sep = quartic.params(sigma=1, gamma=-1, epsilon=0)
    assert sep["T"] == math.inf and sep["period"] == math.inf and sep["Omega0"] == 0
    assert quartic.params(sigma=0, gamma=1, epsilon=0.5)["tau_star"] == math.inf
    unbound = quartic.params(sigma=-1, gamma=-1, epsilon=1)
    for key in ("class", "A1", "A2", "Omega_L", "k", "T", "period", "Omega0", "kappa",
                "tau_star", "dc"):
        assert isinstance(unbound[key], float) and math.isnan(unbound[key]), key
    assert unbound["harmonics"] == []


@pytest.mark.parametrize("case", EQUATIONS.items(), ids=lambda c: c[0])
def test_without_rk4_the_series_alone(case):
    _, kwargs = case
    both = quartic.solve(**kwargs, t=TIMES)
    alone = quartic.solve(**kwargs, t=TIMES, rk4=False)
    assert_same_array(alone["q_spectral"], both["q_spectral"], "q_spectral")
    assert np.isnan(alone["q_rk4"]).all() and alone["q_rk4"].shape == TIMES.shape
    for key in ("dt", "energy_drift", "left_forward", "left_backward"):
        assert math.isnan(alone[key]), key
    assert bits(alone["extent"]) == bits(both["extent"])


def test_without_rk4_no_step_count_limit():
    """Times that RK4 would need more than 1e9 steps to reach."""
    with pytest.raises(ValueError):
        quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=[1e7])
    far = quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=[1e7], rk4=False)
    assert abs(far["q_spectral"][0]) <= far["extent"]
    with pytest.raises(ValueError) as raised:
        quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=[1.0], dt=0.01, rk4=False)
    assert str(raised.value) == "dt: the RK4 step has no use without the reference"
    with pytest.raises(TypeError) as raised:
        quartic.solve(sigma=1, gamma=1, epsilon=0.5, t=[1.0], rk4=0)
    assert str(raised.value) == "rk4: expected a bool, got int"


def test_spacecraft_without_rk4():
    body = BODIES["Fig. 2, C1>C3"]
    both = quartic.spacecraft(**body, t=TIMES)
    alone = quartic.spacecraft(**body, t=TIMES, rk4=np.False_)
    assert np.array_equal(alone["w_spectral"], both["w_spectral"])
    assert np.isnan(alone["w_rk4"]).all() and alone["w_rk4"].shape == TIMES.shape + (3,)
    for key in ("dt", "energy_drift", "L2_drift"):
        assert math.isnan(alone[key]), key
    with pytest.raises(ValueError) as raised:
        quartic.spacecraft(**body, t=TIMES, dt=0.01, rk4=False)
    assert str(raised.value) == "dt: the RK4 step has no use without the reference"
