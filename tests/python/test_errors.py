"""A bad argument raises ValueError with the command's message for the same flags: the
stderr line of `quartic-report SUB` without its "quartic-report SUB: " prefix
(docs/design.md §3, "The Python module")."""
import math

import numpy as np
import pytest
import quartic

from conftest import flag_args

NAN = float("nan")
CASES = [
    ("params", dict(sigma=2, gamma=0, epsilon=1)),
    ("params", dict(sigma=0.5, gamma=0, epsilon=1)),
    ("params", dict(sigma=1, gamma=0, epsilon="abc")),
    ("params", dict(sigma=1, gamma=0, epsilon=NAN)),
    ("params", dict(sigma=1, gamma=0, epsilon=math.inf)),
    ("params", dict(sigma=1, gamma=0, epsilon="1e999")),
    ("params", dict(sigma=1, gamma=0, epsilon=True)),
    ("params", dict(sigma=1, gamma=-1, epsilon=-0.6)),
    ("params", dict(c4=1, c2=-2, energy=-1.5)),
    ("params", dict(sigma=1, gamma=1, epsilon=1, c4=1)),
    ("params", dict(sigma=1, epsilon=0.5)),
    ("params", dict(c4=1, c2=1)),
    ("params", dict()),
    ("params", dict(sigma=1, gamma=0, epsilon=1, tol=2)),
    ("params", dict(sigma=1, gamma=0, epsilon=1, tol=0)),
    ("params", dict(c4=1e308, c2=-1e308, energy=1e308)),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5)),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t=np.array([0.0, NAN]))),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t=np.array([1.0, -math.inf]))),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t="0,,1")),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t=np.array([1.0]), t_end=2, samples=3)),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t_end=2)),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t_end=0, samples=3)),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t_end=2, samples=1)),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t_end=2, samples=2.0)),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t=np.array([1.0]), dt=0.5)),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t=np.array([1.0]), dt=-1e-3)),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t=np.array([1000.0]), dt=1e-12)),
    ("solve", dict(sigma=1, gamma=1, epsilon=0.5, t=np.array([1e300]))),
    ("solve", dict(sigma=-1, gamma=-1, epsilon=1, t=np.array([1.0]))),
    ("solve", dict(c4=-1, c2=1, x0=2, v0=0, t=np.array([1.0]))),
    ("solve", dict(sigma=1, gamma=1, x0=1, t=np.array([1.0]))),
    ("solve", dict(sigma=1, gamma=1, epsilon=1, x0=1, v0=0, t=np.array([1.0]))),
    ("solve", dict(c4=1, c2=1, x0=1e200, v0=0, t=np.array([1.0]))),
    ("spacecraft", dict(omega=[1, 2, 3])),
    ("spacecraft", dict(inertia=[1, 2, 3])),
    ("spacecraft", dict(inertia=[1, 2], omega=[1, 1, 1])),
    ("spacecraft", dict(inertia=[1, -2, 3], omega=[1, 1, 1])),
    ("spacecraft", dict(inertia=[1, 2, 4], omega=[1, 1, 1])),
    ("spacecraft", dict(inertia=[1, 2, 3], omega=[0, 0, 0])),
    ("spacecraft", dict(inertia="3,8,x", omega=[1, 1, 1])),
    ("spacecraft", dict(inertia=[3, 8, 5], omega=[1, 0.1, 0.2], dt=0.01)),
]


@pytest.mark.parametrize("command,kwargs", CASES, ids=lambda c: str(c))
def test_the_message_is_the_commands(cli, command, kwargs):
    r = cli(command, *flag_args(**kwargs), check=False)
    assert r.returncode == 2 and r.stdout == ""
    prefix = f"quartic-report {command}: "
    assert r.stderr.startswith(prefix) and r.stderr.count("\n") == 1, r.stderr
    with pytest.raises(ValueError) as raised:
        getattr(quartic, command)(**kwargs)
    assert str(raised.value) == r.stderr[len(prefix) : -1]


def test_an_empty_array_of_times_is_the_empty_list(cli):
    eq = dict(sigma=1, gamma=1, epsilon=0.5)
    r = cli("solve", *flag_args(**eq), "--t", "", check=False)
    assert r.returncode == 2
    with pytest.raises(ValueError) as raised:
        quartic.solve(**eq, t=np.array([]))
    assert str(raised.value) == r.stderr[len("quartic-report solve: ") : -1]
