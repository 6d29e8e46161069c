name: C5 Well C (20 kN variant)
description: >
  Dissertation Table 3.3, 3.4, 3.4.2. Steel 7850, E 210 GPa, ν 0.29; mud 1298 kg/m³,
  C_f 0.0125; hole 0.31 m; drill pipe OD 0.127, ID 0.108 in 45 m elements, collar in 5 m elements;
  1 mm collar eccentricity. The printed annular velocity of 5 m/s would need about 0.3 m³/s; this
  file uses 600 gal/min with the dynamic Herschel–Bulkley model and the C6 Fann readings.
  Well C: drill pipe 1890 m, collar 145 m (OD 0.171, ID 0.058), 127 rpm; no tool; stabilizer at the
  bit (the same node as the bit's own constraint). Well C was an 8½-in section; the common 0.31 m
  hole is kept as printed.
  Variant at 20 kN, below the buckling WOB (≈ 31 kN), for the time runs; the printed WOB is
  117.5 kN (c5_well_c.yaml).

analysis:
  modes_per_type: 6

material:
  youngs_modulus: 2.1e11
  density: 7850
  poisson_ratio: 0.29

string:
  - {kind: drill_pipe, length: 1890, od: 0.127, id: 0.108, element_length: 45}
  - {kind: drill_collar, length: 145, od: 0.171, id: 0.058, element_length: 5, eccentricity: 0.001}

stabilizers:
  - {distance_from_bit: 0}

bit:
  diameter: 0.31

wellbore:
  diameter: 0.31

fluid:
  model: dynamic-herschel-bulkley
  density: 1298
  flow_rate: 600 gal/min
  viscometer: {3: 8, 6: 10, 100: 32, 200: 46, 300: 58, 600: 92}
  friction_coefficient: 0.0125

operation:
  wob: 20 kN
  rpm: 127

damping:
  modal: {ratio: 0.02, frequencies_hz: [0.2, 20]}

simulation:
  duration: 20.0
  dt: 0.001
  method: newmark
  output_interval: 0.01
  probes: [945, 1962]
  spin_up: 2.0
  summary_start: 10.0
  torque_on_bit:
    model: velocity-weakening
    static_friction: 0.8
    dynamic_friction: 0.5
    decay_rpm: 10

sweep:
  depths: {start: 415, stop: 2035, step: 270}   # bit depth, diss. Fig. 3.11 (270 m steps)
  margin: 0.1
  mode_types: [axial, torsional, lateral]
