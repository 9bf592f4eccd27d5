# Starter experiment: the Wick rotation t -> i tau of every bound regime (Discussion).
# One row per regime and energy: the real-time motion over one period, its
# imaginary-time image (a bounce q(i tau) or a transit -i q(i tau)) with RK4 dots, running
# away at tau* = kappa/Omega_L, and the real-time spectrum beside the line
# exp(-n Omega0 tau*). A last panel: Omega_L tau* from the RK4 escape against kappa read
# off the spectrum, for a sweep of energies in every regime.
# Copy this file, edit it, and run:  quartic-report run my-wick-pairs.yaml
# The full reference is templates/SCHEMA.md.

kind: wick_pairs

title: "Wick rotation across the taxonomy"
size: [13, 16]           # inches
dpi: 150
tolerance: 1e-9          # largest relative |RK4 - closed form| of an image up to 0.9 tau*

# One to 8 rows {regime, epsilon}, `label` optional. Regimes and their energies:
#   single_well (+1,+1), pure_quartic (+1,0), harmonic (0,+1):  eps > 0
#   double_well_over (+1,-1): eps > 0      double_well_inside (+1,-1): -1/2 < eps < 0
#   barrier_well (-1,+1): 0 < eps < 1/2
# Separatrix energies (no period) are refused.
rows:
  - {regime: double_well_inside, epsilon: -0.2}
  - {regime: barrier_well, epsilon: 0.2}
  - {regime: harmonic, epsilon: 1}

samples: 400             # line points per panel
markers: 25              # RK4 dots per image
sweep: 8                 # energies per regime in the summary panel
escape_level: 1e8        # |Q| at which the RK4 image has escaped
spectrum_floor: 1e-12    # harmonics drawn down to this fraction of the largest
