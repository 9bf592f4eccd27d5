# SPDX-License-Identifier: BSD-3-Clause
# %% [markdown]
# # The quartic oscillator from Python
#
# A notebook-style script (`# %%` cells: Jupyter, VS Code and Spyder run them one by one;
# `python3 notebook.py [OUTDIR]` runs them all). It takes one motion of the double well
# U(x) = c4 x⁴ + c2 x² inside one well, prints its spectral parameters (the paper's
# eq:spectral_params: one clock Ω0 = 2π/T, even harmonics and a constant on this branch),
# and plots the exact series beside the RK4 reference with matplotlib.
#
# The module comes from the build (`PYTHONPATH=build/python`) or from the package
# (/usr/lib/python3/dist-packages).

# %%
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display: write a PNG
import matplotlib.pyplot as plt
import numpy as np
import quartic

outdir = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
c4, c2, energy = 1.0, -1.0, -0.1  # trapped in one well: regime even_dc

# %% The spectral parameters (the dict of `quartic-report params`)
p = quartic.params(c4=c4, c2=c2, energy=energy)
print(f"regime {p['regime']}, class {p['class']}, k = {p['k']:.6f}")
print(f"T = {p['T']:.12f} (clock), period = {p['period']:.12f}, Omega0 = {p['Omega0']:.12f}")
print(f"dc = {p['dc']:.12f}")
for h in p["harmonics"][:6]:
    print(f"  n = {h['n']:2d}  {h['kind']}  {h['coefficient']: .6e}")

# %% q(t) from the series and from RK4, three periods
t = np.linspace(0, 3 * p["period"], 600)
q = quartic.solve(c4=c4, c2=c2, energy=energy, t=t)
error = np.abs(q["q_spectral"] - q["q_rk4"]).max()
print(f"max |series - RK4| = {error:.3g} with dt = {q['dt']:.3g}, "
      f"energy drift {q['energy_drift']:.3g}")

# %% The plot
fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5), sharex=True,
                                  gridspec_kw={"height_ratios": [3, 1]})
top.plot(t, q["q_spectral"], lw=2, label="spectral series")
top.plot(t[::15], q["q_rk4"][::15], "o", ms=4, mfc="none", label="RK4")
top.axhline(p["dc"], color="0.6", lw=0.8, ls="--", label="constant term")
top.set_ylabel("q(t)")
top.set_title(f"c4 = {c4:g}, c2 = {c2:g}, E = {energy:g}: "
              f"{p['regime']}, period {p['period']:.4f}")
top.margins(y=0.3)  # room for the legend above the curve
top.legend(loc="upper center", ncol=3, frameon=False)
bottom.plot(t, q["q_spectral"] - q["q_rk4"], color="C3", lw=1)
bottom.set_xlabel("t")
bottom.set_ylabel("series − RK4")
fig.tight_layout()
png = outdir / "quartic-notebook.png"
fig.savefig(png, dpi=100)
print(f"wrote {png}")
