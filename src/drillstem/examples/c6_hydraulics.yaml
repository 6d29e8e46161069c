name: C6 drilling hydraulics case
description: >
  Dissertation Table 4.1 and chapter 4. Drill pipe 1500 m over 200 m collar, stabilizer at
  1650 m; open hole 0.3 m to 1700 m, casing ID 0.445 m to 900 m. Mud 1298 kg/m³ at 0.04 m³/s,
  Fann 35 readings 3/6/100/200/300/600 rpm: 8/10/32/46/58/92; nozzles 3 × 18/32 in, C_d 0.95.
  Table 4.1 and the Appendix F input disagree (0.04 m³/s against 600 gal/min; nozzles 3 × 18
  against 18/18/10): this file follows Table 4.1. Dynamic Herschel–Bulkley fluid model, default
  effective-tension statics; set `bit_pressure_load: dissertation` to apply the dissertation's
  dynamic pressures as end loads (docs/theory/model.md, Drilling fluid).

analysis:
  theory: euler-bernoulli
  modes_per_type: 10

material:
  youngs_modulus: 2.1e11
  density: 7850
  poisson_ratio: 0.29

string:
  - kind: drill_pipe
    length: 1500
    od: 0.127
    id: 0.109
    element_length: 50
  - kind: drill_collar
    length: 200
    od: 0.216
    id: 0.054
    element_length: 10

stabilizers:
  - {depth: 1650}

bit:
  diameter: 0.3

wellbore:
  diameter: 0.3
  casing: [{shoe_depth: 900, id: 0.445}]

fluid:
  model: dynamic-herschel-bulkley
  density: 1298
  flow_rate: 0.04
  viscometer: {3: 8, 6: 10, 100: 32, 200: 46, 300: 58, 600: 92}
  friction_coefficient: 0.0125
  bit_nozzles: [18, 18, 18]
  discharge_coefficient: 0.95
  bit_pressure_load: effective-tension
  yield_stress_method: dissertation

operation:
  wob: 100 kN
  rpm: 10 rad/s
