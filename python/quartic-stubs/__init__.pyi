# SPDX-License-Identifier: BSD-3-Clause
"""Types of the module quartic (docs/design.md §3, "The Python module"), for mypy and
editors. A scalar t gives scalars (numpy.float64) and arrays of the item's shape; an
array t arrays of its shape (+ the item's). Numbers that are infinite are inf, those that
do not apply nan."""
import os
from typing import Any, Sequence, TypedDict, Union, overload

import numpy as np
from numpy.typing import NDArray

__version__: str

# A real number: a float, an int or a numpy scalar of a real dtype (not a bool or a str).
_Real = Union[float, int, np.floating[Any], np.integer[Any]]
_Integer = Union[int, np.integer[Any]]
# Real numbers in a sequence or an array (any shape for t, 1-D of three for a body).
_Reals = Union[Sequence[_Real], NDArray[np.floating[Any]], NDArray[np.integer[Any]]]
_Path = Union[str, bytes, "os.PathLike[str]", "os.PathLike[bytes]"]
_Array = NDArray[np.float64]

class _Archetype(TypedDict):
    sigma: int
    gamma: int

class _Harmonic(TypedDict):
    n: int
    kind: str  # 'cos' or 'sin'
    coefficient: float  # length

# "class" is a keyword: the functional form.
_Params = TypedDict(
    "_Params",
    {
        "archetype": _Archetype,
        "class": float,  # 1 or 2; nan when unbound
        "regime": str,
        "A0": float,
        "A1": float,
        "A2": float,
        "zeta": float,
        "Omega_L": float,  # rad per time unit
        "k": float,
        "T": float,  # time; inf on a separatrix
        "period": float,  # time
        "Omega0": float,  # rad per time unit
        "kappa": float,
        "tau_star": float,  # time; inf for the harmonic archetype
        "dc": float,  # length
        "harmonics": list[_Harmonic],
    },
)

class _Solution(TypedDict):
    t: _Array  # time, t's shape
    q_spectral: _Array  # length
    q_rk4: _Array  # length; nan where the reference left, and without it
    dt: float  # time; nan without the reference
    energy_drift: float
    extent: float  # length
    left_forward: float  # time; nan when the reference stayed
    left_backward: float

class _ScalarSolution(TypedDict):
    t: np.float64
    q_spectral: np.float64
    q_rk4: np.float64
    dt: float
    energy_drift: float
    extent: float
    left_forward: float
    left_backward: float

_Axis = TypedDict(
    "_Axis",
    {
        "axis": int,
        "class": int,
        "regime": str,
        "parity": str,
        "dc": float,
        "harmonics": list[_Harmonic],
    },
)

class _Body(TypedDict):
    E: float
    L2: float
    C1: float
    C3: float
    T: float  # time
    Omega0: float  # rad per time unit
    branch: str  # 'C1>C3' or 'C3>C1'
    axes: list[_Axis]

class _BodyRates(TypedDict):
    t: _Array  # t's shape
    w_spectral: _Array  # t's shape + (3,), rad per time unit
    w_rk4: _Array  # nan without the reference
    dt: float
    energy_drift: float  # relative
    L2_drift: float  # relative

class _ScalarBodyRates(TypedDict):
    t: np.float64
    w_spectral: _Array  # (3,)
    w_rk4: _Array
    dt: float
    energy_drift: float
    L2_drift: float

class _Precession(TypedDict):
    L: float  # |L|
    reference_axis: int  # 1..3
    mean_precession_rate: float  # rad per time unit
    precession_rate_period: float  # time; 0 when the rate is constant

class _Attitude(TypedDict):
    t: _Array  # t's shape
    quaternion: _Array  # t's shape + (4,): x, y, z, w (scalar last), w >= 0
    rotation: _Array  # t's shape + (3, 3): body to inertial, Z along L
    omega: _Array  # t's shape + (3,), rad per time unit

class _ScalarAttitude(TypedDict):
    t: np.float64
    quaternion: _Array  # (4,)
    rotation: _Array  # (3, 3)
    omega: _Array  # (3,)

def params(
    *,
    sigma: _Real | None = ...,
    gamma: _Real | None = ...,
    epsilon: _Real | None = ...,
    c4: _Real | None = ...,
    c2: _Real | None = ...,
    energy: _Real | None = ...,
    tol: _Real | None = ...,
) -> _Params: ...
@overload
def solve(
    *,
    sigma: _Real | None = ...,
    gamma: _Real | None = ...,
    epsilon: _Real | None = ...,
    c4: _Real | None = ...,
    c2: _Real | None = ...,
    energy: _Real | None = ...,
    x0: _Real | None = ...,
    v0: _Real | None = ...,
    t: _Real,
    t_end: None = ...,
    samples: None = ...,
    dt: _Real | None = ...,
    rk4: bool = ...,
) -> _ScalarSolution: ...
@overload
def solve(
    *,
    sigma: _Real | None = ...,
    gamma: _Real | None = ...,
    epsilon: _Real | None = ...,
    c4: _Real | None = ...,
    c2: _Real | None = ...,
    energy: _Real | None = ...,
    x0: _Real | None = ...,
    v0: _Real | None = ...,
    t: _Reals | None = ...,
    t_end: _Real | None = ...,
    samples: _Integer | None = ...,
    dt: _Real | None = ...,
    rk4: bool = ...,
) -> _Solution: ...
@overload
def spacecraft(
    *,
    inertia: _Reals,
    omega: _Reals,
    t: _Real,
    t_end: None = ...,
    samples: None = ...,
    dt: _Real | None = ...,
    rk4: bool = ...,
) -> _ScalarBodyRates: ...
@overload
def spacecraft(
    *,
    inertia: _Reals,
    omega: _Reals,
    t: _Reals,
    t_end: None = ...,
    samples: None = ...,
    dt: _Real | None = ...,
    rk4: bool = ...,
) -> _BodyRates: ...
@overload
def spacecraft(
    *,
    inertia: _Reals,
    omega: _Reals,
    t: None = ...,
    t_end: _Real,
    samples: _Integer,
    dt: _Real | None = ...,
    rk4: bool = ...,
) -> _BodyRates: ...
@overload
def spacecraft(
    *,
    inertia: _Reals,
    omega: _Reals,
    t: None = ...,
    t_end: None = ...,
    samples: None = ...,
    dt: None = ...,
    rk4: bool = ...,
) -> _Body: ...
@overload
def attitude(
    *, inertia: _Reals, omega: _Reals, t: _Real, t_end: None = ..., samples: None = ...
) -> _ScalarAttitude: ...
@overload
def attitude(
    *, inertia: _Reals, omega: _Reals, t: _Reals, t_end: None = ..., samples: None = ...
) -> _Attitude: ...
@overload
def attitude(
    *, inertia: _Reals, omega: _Reals, t: None = ..., t_end: _Real, samples: _Integer
) -> _Attitude: ...
@overload
def attitude(
    *, inertia: _Reals, omega: _Reals, t: None = ..., t_end: None = ..., samples: None = ...
) -> _Precession: ...
def pendulum(
    *,
    omega0: _Real,
    energy: _Real | None = ...,
    theta0: _Real | None = ...,
    dtheta0: _Real | None = ...,
    tol: _Real | None = ...,
    t: _Real | _Reals | None = ...,
    t_end: _Real | None = ...,
    samples: _Integer | None = ...,
    dt: _Real | None = ...,
    rk4: bool = ...,
) -> dict[str, Any]: ...
def run(
    path: _Path | Sequence[_Path],
    outdir: _Path | None = ...,
    formats: str | Sequence[str] | None = ...,
    *,
    jobs: _Integer | None = ...,
    paper: _Path | None = ...,
    html: _Path | None = ...,
    no_fail: bool = ...,
) -> list[str]: ...

class ComparisonsFailed(Exception):
    files: list[str]
    failures: list[str]

class Figure:
    def png(self) -> bytes: ...
    def _repr_png_(self) -> bytes: ...
    def pdf(self) -> bytes: ...
    def svg(self) -> bytes: ...
    def to_numpy(self) -> NDArray[np.uint8]: ...  # (height, width, 4), RGBA
    @property
    def data(self) -> dict[str, Any]: ...  # NAME.json
    @property
    def name(self) -> str: ...
    @property
    def kind(self) -> str: ...

def figure(source: _Path) -> Figure: ...
