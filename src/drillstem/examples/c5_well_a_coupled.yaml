name: C5 Well A, coupled run
description: >
  The coupled time run of Well A: wall contact at every node, an RGD bit driven
  from the hook at the steady rate of penetration of the WOB, a downhole sensor at 5 cm.
  Dissertation Table 3.3, 3.4, 3.4.2. Steel 7850, E 210 GPa, ν 0.29; mud 1298 kg/m³,
  C_f 0.0125; hole 0.31 m; drill pipe OD 0.127, ID 0.108 in 45 m elements, collar in 5 m elements;
  1 mm collar eccentricity. The printed annular velocity of 5 m/s would need about 0.3 m³/s; this
  file uses 600 gal/min with the dynamic Herschel–Bulkley model and the C6 Fann readings.
  Well A: drill pipe 1080 m, collar 215 m (OD 0.216, ID 0.054), WOB 39.5 kN, 150 rpm; a TVS of
  7200 kN·m/rad, 3 m long, with its lower end 45 m above the bit (collar split 167 + tool + 45 m);
  stabilizer 35 m above the bit (printed twice).

analysis:
  modes_per_type: 6

material:
  youngs_modulus: 2.1e11
  density: 7850
  poisson_ratio: 0.29

string:
  - {kind: drill_pipe, length: 1080, od: 0.127, id: 0.108, element_length: 45}
  - {kind: drill_collar, length: 167, od: 0.216, id: 0.054, element_length: 5, eccentricity: 0.001}
  - {kind: torsional_vibration_sub, length: 3, od: 0.216, id: 0.054, torsional_stiffness: 7.2e6, torsional_damping: 1.0e4}
  - {kind: drill_collar, length: 45, od: 0.216, id: 0.054, element_length: 5, eccentricity: 0.001}

stabilizers:
  - {distance_from_bit: 35}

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
  bit_nozzles: [18, 18, 18]  # as C5-A (C6's nozzles): the hydraulics run too

operation:
  wob: 39.5 kN
  rpm: 150

damping:
  modal: {ratio: 0.02, frequencies_hz: [0.2, 20]}

simulation:
  model: coupled
  duration: 20.0
  dt: auto
  method: newmark
  output_interval: 0.01
  probes: [540, 1200, 1250]
  spin_up: 2.0
  summary_start: 10.0
  sensor: {radius: 0.05}
  bit_rock:              # Richard, Germay and Detournay (2007) orders of magnitude
    model: rgd
    blades: 4
    epsilon: 60 MPa
    zeta: 0.6
    sigma: 60 MPa
    gamma: 1.0
    mu: 0.6
    contact_length: 1.2 mm

sweep:
  depths: {start: 485, stop: 1295, step: 270}   # bit depth, diss. Fig. 3.11 (270 m steps)
  margin: 0.1
  mode_types: [axial, torsional, lateral]
