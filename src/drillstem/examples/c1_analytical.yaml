name: C1 simplified drill stem (analytical verification)
description: >
  Dissertation Table 2.1, section 2.3.2 and Appendix F. 1600 m drill pipe over 200 m collar,
  stabilizer at the joint, unstressed (no gravity, no WOB, no fluid). Boundary conditions as the
  analytical solutions: axial fixed at top and bit; torsion fixed at top, free at the bit; lateral
  clamped at top and bit (the package default pins the bit: here its slope is fixed too) and
  pinned at the stabilizer. The dissertation meshes the drill pipe in 20 m elements; we use 10 m,
  with which the first 10 axial and torsional modes are within 0.5 % of the exact solution.

analysis:
  theory: euler-bernoulli
  rotary_inertia: true
  gravity: false
  modes_per_type: 10

material:
  youngs_modulus: 2.0e11
  density: 7850
  poisson_ratio: 0.29
  shear_coefficient: 0.857142857142857

string:
  - kind: drill_pipe
    length: 1600
    od: 0.127
    id: 0.095
    element_length: 10
  - kind: drill_collar
    length: 200
    od: 0.2286
    id: 0.0762
    element_length: 2

stabilizers:
  - {depth: 1600}

boundary:
  top: {axial: fixed, lateral: fixed, slope: fixed, torsion: fixed}
  bit: {axial: fixed, lateral: fixed, slope: fixed, torsion: free}

operation:
  wob: 0
  rpm: 0
