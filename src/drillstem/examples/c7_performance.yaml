name: C7 12¼-in section (drilling performance)
description: >
  Dissertation Table 5.1 and chapter 5. Drill pipe to surface (OD 0.127, ID 0.109) in 50 m
  elements, heavy-weight drill pipe 140 m (OD 0.127, ID 0.0762) in 10 m, collar 176 m (OD 0.2032,
  ID 0.07145) in 4 m; hole and bit 0.3 m to 3360 m, casing ID 0.315 m to 1800 m; stabilizers 20 and
  60 m above the bit; steel 7850, E 2.1×10¹¹, ν 0.29; mud 1650 kg/m³, C_f 0.0125, 600 gal/min;
  nozzles read as 2 × 18 and 4 × 14 /32 in; Fann readings 6/7/20/30/40/70 at 3/6/100/200/300/600
  rpm; PDC bit with 6 blades; the mud motor is not modelled. The sweep follows the drilled
  parameters of the two zones: 7 t at 160 rpm to 3100 m (zone 1, 2900–3100 m), 8 t at 190 rpm
  from 3200 m (zone 2, 3200–3360 m), linear in between.

analysis:
  modes_per_type: 6
  excitation_orders: {lateral: [1], axial: [1], torsional: [1]}

material:
  youngs_modulus: 2.1e11
  density: 7850
  poisson_ratio: 0.29

string:
  - {kind: drill_pipe, length: 3044, od: 0.127, id: 0.109, element_length: 50}
  - {kind: heavy_weight_drill_pipe, length: 140, od: 0.127, id: 0.0762, element_length: 10}
  - {kind: drill_collar, length: 176, od: 0.2032, id: 0.07145, element_length: 4}

stabilizers:
  - {distance_from_bit: 20}
  - {distance_from_bit: 60}

bit:
  diameter: 0.3
  type: pdc
  blades: 6

wellbore:
  diameter: 0.3
  casing: [{shoe_depth: 1800, id: 0.315}]

fluid:
  model: dynamic-herschel-bulkley
  density: 1650
  flow_rate: 600 gal/min
  viscometer: {3: 6, 6: 7, 100: 20, 200: 30, 300: 40, 600: 70}
  friction_coefficient: 0.0125
  bit_nozzles: [18, 18, 14, 14, 14, 14]

operation:
  wob: 7 tonne_force
  rpm: 160

sweep:
  depths: {start: 1000, stop: 3340, step: 60}       # 40 bit depths
  wob: {table: [[0, 68646.5], [3100, 68646.5], [3200, 78453.2], [3360, 78453.2]]}   # 7 t, 8 t
  rpm: {table: [[0, 160], [3100, 160], [3200, 190], [3360, 190]]}
  margin: 0.1
  mode_types: [axial, torsional, lateral]

window:
  zone: {top: 2900, bottom: 3100}      # zone 1
  log: c7_zone1.las                    # synthetic, built to the zone statistics (diss. Table 5.1)
  wob: {start: 2.0e4, stop: 2.0e5, step: 1.0e4}
  rpm: {start: 60, stop: 240, step: 5}
  margin: 0.1
  rop_model: warren
  rop_constants: {calibrate: {top: 2900, bottom: 3100}}
  ucs: {correlation: horsrud}
  mse_efficiency: 0.35
  bit_wear: 0
  f_hyd: 1.0
  bit_friction: 0.5
