name: C5 Well B, 15° tangent
description: >
  Well B of case C5 (docs/validation.md) in a directional hole: vertical to 300 m, a 2°/30 m build to
  15° (300–525 m MD), a 15° tangent to the bit, its BHA lying on the low side.
  Dissertation Table 3.3, 3.4, 3.4.2. Steel 7850, E 210 GPa, ν 0.29; mud 1298 kg/m³,
  C_f 0.0125; hole 0.31 m; drill pipe OD 0.127, ID 0.108 in 45 m elements, collar in 5 m elements;
  1 mm collar eccentricity. The printed annular velocity of 5 m/s would need about 0.3 m³/s; this
  file uses 600 gal/min with the dynamic Herschel–Bulkley model and the C6 Fann readings.
  Well B: drill pipe 1350 m, collar printed "28 m" (OD 0.203, ID 0.0605) — the IVS sits 115 m
  above the bit, so the printed length lost a digit: we read 280 m. WOB 44 kN, 150 rpm; IVS 1500 kg,
  offsets 0.03/0.01 m, 3 m long, centred 115 m above the bit (collar split 163.5 + tool + 113.5 m);
  stabilizers 10 and 20 m above the bit.

analysis:
  modes_per_type: 6

material:
  youngs_modulus: 2.1e11
  density: 7850
  poisson_ratio: 0.29

string:
  - {kind: drill_pipe, length: 1350, od: 0.127, id: 0.108, element_length: 45}
  - {kind: drill_collar, length: 163.5, od: 0.203, id: 0.0605, element_length: 5, eccentricity: 0.001}
  - {kind: imbalance_vibration_sub, length: 3, od: 0.203, id: 0.0605, unbalance_mass: 1500, offset_y: 0.03, offset_z: 0.01}
  - {kind: drill_collar, length: 113.5, od: 0.203, id: 0.0605, element_length: 5, eccentricity: 0.001}

stabilizers:
  - {distance_from_bit: 10}
  - {distance_from_bit: 20}

bit:
  diameter: 0.31

wellbore:
  diameter: 0.31
  survey: [[0, 0, 0], [300, 0, 0], [525, 15, 40], [2000, 15, 40]]

fluid:
  model: dynamic-herschel-bulkley
  density: 1298
  flow_rate: 600 gal/min
  viscometer: {3: 8, 6: 10, 100: 32, 200: 46, 300: 58, 600: 92}
  friction_coefficient: 0.0125

operation:
  wob: 44 kN
  rpm: 150

damping:
  modal: {ratio: 0.02, frequencies_hz: [0.2, 20]}

simulation:
  duration: 20.0
  dt: 0.001
  method: newmark
  output_interval: 0.01
  probes: [675, 1490]
  spin_up: 2.0
  summary_start: 10.0
  torque_on_bit:
    model: velocity-weakening
    static_friction: 0.8
    dynamic_friction: 0.5
    decay_rpm: 10

sweep:
  depths: {start: 553, stop: 1633, step: 270}   # bit depth, diss. Fig. 3.11 (270 m steps)
  margin: 0.1
  mode_types: [axial, torsional, lateral]
