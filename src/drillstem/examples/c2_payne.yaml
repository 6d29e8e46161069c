name: C2 Payne (1992) BHA
description: >
  Dissertation Table 2.2 and 2.3. Heavy-weight drill pipe over a drill collar, five pinned
  stabilizers (3.8, 23.6, 34.3, 44.9, 49.5 m from the top of the BHA), top clamped, bit laterally
  free, dry, WOB 100 kN. How the dissertation applied the 100 kN is not stated; this file is the
  reading "gravity with 100 kN at the bit" (1.601 / 4.086 / 5.128 Hz). Set gravity false for the
  uniform-compression reading, and WOB 0 as well for the unloaded one. Payne reports 1.700, 4.200,
  5.200 Hz. The string has no drill pipe, so it is its own BHA model.

analysis:
  theory: euler-bernoulli
  gravity: true
  modes_per_type: 3

material:
  youngs_modulus: 2.0e11
  density: 7833
  poisson_ratio: 0.29
  shear_coefficient: 0.857142857142857

string:
  - kind: heavy_weight_drill_pipe
    length: 34.3
    od: 0.171
    id: 0.071
    element_length: 0.5
  - kind: drill_collar
    length: 16.9
    od: 0.203
    id: 0.071
    element_length: 0.5

stabilizers:
  - {depth: 3.8}
  - {depth: 23.6}
  - {depth: 34.3}
  - {depth: 44.9}
  - {depth: 49.5}

boundary:
  top: {axial: fixed, lateral: fixed, slope: fixed, torsion: fixed}
  bit: {axial: fixed, lateral: free, slope: free, torsion: free}

operation:
  wob: 100 kN
  rpm: 0
