name: C3 parametric base case
description: >
  Dissertation Table 2.4 and section 2.4. The table swaps the OD and ID columns of the drill pipe;
  we read OD 0.127 m, ID 0.095 m. Stabilizers are given from the bit (20 m and 2 m) so that sweeps
  of the lengths keep them in the collar. Reference fluid model with the printed annular velocity
  of 1.5 m/s. The dissertation's lateral numbers are full-string lateral modes: use
  `drillstem modal --all-lateral` to list them (scope: string).

analysis:
  theory: euler-bernoulli
  modes_per_type: 10

material:
  youngs_modulus: 2.0e11
  density: 7833
  poisson_ratio: 0.29

string:
  - kind: drill_pipe
    length: 1600
    od: 0.127
    id: 0.095
    element_length: 20
  - kind: drill_collar
    length: 200
    od: 0.229
    id: 0.076
    element_length: 2

stabilizers:
  - {distance_from_bit: 20}
  - {distance_from_bit: 2}

bit:
  diameter: 0.3

wellbore:
  diameter: 0.3

fluid:
  model: reference
  density: 1200
  annular_velocity: 1.5
  friction_coefficient: 0.0125

operation:
  wob: 100 kN
  rpm: 10 rad/s
