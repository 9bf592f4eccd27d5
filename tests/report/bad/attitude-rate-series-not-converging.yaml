# expect: 6:5: expected body 1 to be a torque-free body the core can solve, got quartic::core::TorqueFreeAttitude: the trapezoid sums of the precession rate did not converge
# Found by the fuzzer (tests/fuzz): panels far out make I1 ≈ I3 (5184282, 198, 5184210), so
# the precession rate needs more than 2^20 samples a period; refused after seconds, no hang.
kind: attitude
bodies:
  - spacecraft:
      bus: {mass: 500, size: [1.2, 1.5, 1.8]}
      panels: {mass: 20, width: 1.0, length: 4.0, thickness: 0.03, offset: 360, axis: 2}
    omega: [0.002, 0.002, 0.5]
