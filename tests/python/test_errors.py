# SPDX-License-Identifier: BSD-3-Clause
"""A bad argument raises as SciPy's functions do (docs/design.md §3, "The Python module"):
a value of the wrong type TypeError, a bad value ValueError, each message starting with
the keyword (`epsilon: expected a finite number, got nan`). The command refuses the same
values (exit status 2, one line) naming the flag of the same name."""
import math

import numpy as np
import pytest
import quartic

from conftest import flag_args

NAN = float("nan")
INF = math.inf
EQ = dict(sigma=1, gamma=1, epsilon=0.5)
BODY = dict(inertia=[3, 8, 5], omega=[1, 0.1, 0.2])

VALUE_ERRORS = [
    ("params", dict(sigma=2, gamma=0, epsilon=1), "sigma: expected -1, 0 or 1, got 2"),
    ("params", dict(sigma=0.5, gamma=0, epsilon=1), "sigma: expected -1, 0 or 1, got 0.5"),
    ("params", dict(sigma=NAN, gamma=0, epsilon=1), "sigma: expected -1, 0 or 1, got nan"),
    ("params", dict(sigma=1, gamma=0, epsilon=NAN), "epsilon: expected a finite number, got nan"),
    ("params", dict(sigma=1, gamma=0, epsilon=INF), "epsilon: expected a finite number, got inf"),
    ("params", dict(c4=-INF, c2=1, energy=1), "c4: expected a finite number, got -inf"),
    ("params", dict(sigma=1, gamma=0, epsilon=10**400),
     "epsilon: expected a finite number, got an int out of the range of a double"),
    ("params", dict(sigma=1, gamma=-1, epsilon=-0.6),
     "epsilon: -0.6 is below the potential minimum -0.5, where no motion exists"),
    ("params", dict(c4=1, c2=-2, energy=-1.5),
     "energy: -1.5 is below the potential minimum -1, where no motion exists"),
    ("params", dict(sigma=1, gamma=1, epsilon=1, c4=1),
     "c4: the physical form (c4, c2, energy) cannot be combined with the backbone form "
     "(sigma, gamma, epsilon)"),
    ("params", dict(sigma=1, epsilon=0.5), "gamma: required with sigma"),
    ("params", dict(c4=1, c2=1), "energy: required to give the energy"),
    ("params", dict(), "missing the equation: give sigma=S gamma=G epsilon=E or c4=A c2=B energy=E"),
    ("params", dict(sigma=1, gamma=0, epsilon=1, tol=2), "tol: expected a number in (0, 1), got 2"),
    ("params", dict(sigma=1, gamma=0, epsilon=1, tol=0), "tol: expected a number in (0, 1), got 0"),
    ("params", dict(sigma=1, gamma=0, epsilon=1, tol=NAN), "tol: expected a finite number, got nan"),
    ("params", dict(c4=1e308, c2=-1e308, energy=1e308),
     "c4, c2, energy: the parameters of this bound motion overflow a double (A0, zeta not "
     "finite, with c4 = 1e+308, c2 = -1e+308, E = 1e+308); give an equation whose parameters "
     "fit"),
    ("solve", EQ, "t: required: give t=[T1, T2, ...] or t_end=T samples=N"),
    ("solve", dict(EQ, t=np.array([0.0, NAN])), "t: expected finite numbers, got nan (item 2)"),
    ("solve", dict(EQ, t=[1.0, -INF]), "t: expected finite numbers, got -inf (item 2)"),
    # any shape, read in C order
    ("solve", dict(EQ, t=np.array([[0.0, 1.0], [INF, 2.0]])),
     "t: expected finite numbers, got inf (item 3)"),
    ("solve", dict(EQ, t=np.array([])), "t: expected at least one number, got none"),
    ("solve", dict(EQ, t=[]), "t: expected at least one number, got none"),
    ("solve", dict(EQ, t=NAN), "t: expected finite numbers, got nan (item 1)"),
    ("solve", dict(EQ, t=np.array([1.0]), t_end=2, samples=3),
     "t: cannot be combined with t_end (give a list of times or an end time and a sample count)"),
    ("solve", dict(EQ, t_end=2), "samples: required with t_end"),
    ("solve", dict(EQ, t_end=0, samples=3), "t_end: expected a nonzero finite time, got 0"),
    ("solve", dict(EQ, t_end=INF, samples=3), "t_end: expected a finite number, got inf"),
    ("solve", dict(EQ, t_end=2, samples=1), "samples: expected an integer from 2 to 1000000, got 1"),
    ("solve", dict(EQ, t_end=2, samples=np.int64(10**7)),
     "samples: expected an integer from 2 to 1000000, got 10000000"),
    ("solve", dict(EQ, t=[1.0], dt=0.5),
     "dt: expected a step of at most 0.1 (the cap of dt in experiment files: a longer RK4 step "
     "does not follow the motion), got 0.5"),
    ("solve", dict(EQ, t=[1.0], dt=-1e-3), "dt: expected a positive finite step, got -0.001"),
    ("solve", dict(EQ, t=[1.0], dt=NAN), "dt: expected a finite number, got nan"),
    ("solve", dict(EQ, t=[1000.0], dt=1e-12),
     "dt: reaching |t| = 1000 with the RK4 step 1e-12 takes 1e+15 steps, more than 1e+09"),
    ("solve", dict(EQ, t=[1e300]),
     "t: reaching |t| = 1e+300 with the RK4 step 0.0021247980905266996 takes 4.71e+302 steps, "
     "more than 1e+09"),
    ("solve", dict(sigma=-1, gamma=-1, epsilon=1, t=[1.0]),
     "epsilon: the motion at energy 1 is unbound (it runs away to infinity); solve needs a bound "
     "motion"),
    ("solve", dict(c4=-1, c2=1, x0=2, v0=0, t=[1.0]),
     "x0: the motion at energy -12 is unbound (it runs away to infinity); solve needs a bound "
     "motion"),
    ("solve", dict(sigma=1, gamma=1, x0=1, t=[1.0]), "v0: required with x0"),
    ("solve", dict(sigma=1, gamma=1, x0=1, v0=NAN, t=[1.0]),
     "v0: expected a finite number, got nan"),
    ("solve", dict(sigma=1, gamma=1, epsilon=1, x0=1, v0=0, t=[1.0]),
     "x0: cannot be combined with epsilon (give the energy or the initial state)"),
    ("solve", dict(c4=1, c2=1, x0=1e200, v0=0, t=[1.0]),
     "x0: the energy of (x0, v0) = (1e+200, 0) overflows a double"),
    ("spacecraft", dict(omega=[1, 2, 3]), "inertia: required"),
    ("spacecraft", dict(inertia=[1, 2, 3]), "omega: required"),
    ("spacecraft", dict(inertia=[1, 2], omega=[1, 1, 1]),
     "inertia: expected three positive moments I1,I2,I3, got 2 numbers in [1, 2]"),
    ("spacecraft", dict(inertia=np.array([1.0, 2.0, 3.0, 4.0]), omega=(1, 1, 1)),
     "inertia: expected three positive moments I1,I2,I3, got 4 numbers in [1, 2, 3, 4]"),
    ("spacecraft", dict(inertia=[1, -2, 3], omega=[1, 1, 1]),
     "inertia: expected three positive moments I1,I2,I3, got [1, -2, 3]"),
    ("spacecraft", dict(inertia=(1, 2, 4), omega=[1, 1, 1]),
     "inertia: expected moments a body can have (each at most the sum of the other two), got "
     "[1, 2, 4]: I3 = 4 > I1 + I2 = 3"),
    ("spacecraft", dict(inertia=[1, 2, 3], omega=np.zeros(3)),
     "omega: expected a nonzero angular velocity, got [0, 0, 0] (a body at rest)"),
    ("spacecraft", dict(inertia=[1, 2, 3], omega=[1, NAN, 0]),
     "omega: expected finite numbers, got nan (item 2)"),
    ("spacecraft", dict(BODY, dt=0.01), "dt: needs sample times (t, or t_end and samples)"),
]


def flag_head(message):
    """The names a message starts with, as the command's flags ("t_end" is "--t-end")."""
    head, _, _ = message.partition(": ")
    if head.startswith("missing"):
        return head
    return ", ".join("--" + name.replace("_", "-") for name in head.split(", "))


@pytest.mark.parametrize("command,kwargs,message", VALUE_ERRORS, ids=lambda c: str(c))
def test_a_bad_value_raises_value_error_naming_the_keyword(cli, command, kwargs, message):
    with pytest.raises(ValueError) as raised:
        getattr(quartic, command)(**kwargs)
    assert str(raised.value) == message
    r = cli(command, *flag_args(**kwargs), check=False)
    assert r.returncode == 2 and r.stdout == "" and r.stderr.count("\n") == 1, r.stderr
    assert r.stderr.startswith(f"quartic-report {command}: {flag_head(message)}: "), r.stderr


def test_an_array_of_moments_must_be_flat():
    with pytest.raises(ValueError) as raised:
        quartic.spacecraft(inertia=np.array([[3, 8, 5]]), omega=[1, 1, 1])
    assert str(raised.value) == "inertia: expected a sequence of numbers, got an array of 2 dimensions"


TYPE_ERRORS = [
    ("params", dict(sigma=1, gamma=0, epsilon="abc"),
     "epsilon: expected a real number (float or int), got str"),
    ("params", dict(sigma=1, gamma=0, epsilon="0.5"),
     "epsilon: expected a real number (float or int), got str"),
    ("params", dict(sigma=1, gamma=0, epsilon=True),
     "epsilon: expected a real number (float or int), got bool"),
    ("params", dict(sigma=np.True_, gamma=0, epsilon=1),
     "sigma: expected a real number (float or int), got numpy.bool_"),
    ("params", dict(sigma=1, gamma=0, epsilon=[0.5]),
     "epsilon: expected a real number (float or int), got list"),
    ("params", dict(sigma=1, gamma=0, epsilon=np.array([0.5])),
     "epsilon: expected a real number (float or int), got numpy.ndarray"),
    ("params", dict(sigma=1, gamma=0, epsilon=1 + 2j),
     "epsilon: expected a real number (float or int), got complex"),
    ("params", dict(sigma=1, gamma=0, epsilon=1, tol="1e-6"),
     "tol: expected a real number (float or int), got str"),
    ("solve", dict(EQ, t="0,1"), "t: expected real numbers, got str"),
    ("solve", dict(EQ, t=[0, None]), "t: expected real numbers, got list of dtype object"),
    ("solve", dict(EQ, t=np.array([0, 1 + 1j])),
     "t: expected real numbers, got numpy.ndarray of dtype complex128"),
    ("solve", dict(EQ, t=True), "t: expected real numbers, got bool"),
    ("solve", dict(EQ, t_end=2, samples=2.0), "samples: expected an int, got float"),
    ("solve", dict(EQ, t_end=2, samples=True), "samples: expected an int, got bool"),
    ("solve", dict(EQ, t_end=2, samples="3"), "samples: expected an int, got str"),
    ("solve", dict(EQ, t=[1.0], dt="0.01"), "dt: expected a real number (float or int), got str"),
    ("spacecraft", dict(inertia="3,8,5", omega=[1, 1, 1]), "inertia: expected real numbers, got str"),
    ("spacecraft", dict(inertia=3, omega=[1, 1, 1]),
     "inertia: expected a sequence of real numbers, got int"),
    ("spacecraft", dict(inertia=[3, 8, None], omega=[1, 1, 1]),
     "inertia: expected real numbers, got list of dtype object"),
]


@pytest.mark.parametrize("command,kwargs,message", TYPE_ERRORS, ids=lambda c: str(c))
def test_a_wrong_type_raises_type_error_naming_the_keyword(command, kwargs, message):
    with pytest.raises(TypeError) as raised:
        getattr(quartic, command)(**kwargs)
    assert str(raised.value) == message
