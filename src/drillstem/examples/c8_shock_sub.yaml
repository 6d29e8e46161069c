name: C8 Appendix F BHA — shock sub (20 kN)
description: >
  The 12¼-in BHA of the dissertation's Appendix F input file. Drill pipe 1500 m (OD 0.127,
  ID 0.1087, 50 m elements) over eight BHA components with the equivalent densities of tools;
  stabilizer 150 m below the drill pipe; hole 0.3 m, casing ID 0.445 m to 800 m; mud 1297.6 kg/m³ at
  600 gal/min (reference model), nozzles 18/18/10; 100 rpm; 1 mm eccentricity on the first collar.
  An axial shock sub of 4.205×10⁶ N/m, 3 m long with its upper end at 1600 m (100 m below the
  drill pipe), splitting the first collar; WOB 20 kN (printed 150 kN buckles the BHA).

analysis:
  modes_per_type: 6

material:
  youngs_modulus: 2.1e11
  density: 7850
  poisson_ratio: 0.29

string:
  - {kind: drill_pipe, length: 1500, od: 0.127, id: 0.1087, element_length: 50}
  - {kind: drill_collar, length: 100, od: 0.216, id: 0.054, density: 7850, element_length: 5, eccentricity: 0.001}
  - {kind: shock_sub, length: 3, od: 0.216, id: 0.054, axial_stiffness: 4.205e6, axial_damping: 1.0e4}
  - {kind: drill_collar, length: 97, od: 0.216, id: 0.054, density: 7850, element_length: 5, eccentricity: 0.001}
  - {kind: drill_collar, length: 10, od: 0.17145, id: 0.07137, density: 3618, element_length: 5}
  - {kind: drill_collar, length: 10, od: 0.1651, id: 0.06985, density: 7695, element_length: 5}
  - {kind: drill_collar, length: 85, od: 0.17145, id: 0.07137, density: 7618, element_length: 5}
  - {kind: drill_collar, length: 20, od: 0.17145, id: 0.07137, density: 7850, element_length: 5}
  - {kind: drill_collar, length: 15, od: 0.17145, id: 0.07137, density: 8466, element_length: 5}
  - {kind: drill_collar, length: 14, od: 0.17145, id: 0.12, density: 1500, element_length: 5}
  - {kind: drill_collar, length: 3, od: 0.17145, id: 0.07137, density: 2931, element_length: 5}

stabilizers:
  - {depth: 1650}

bit:
  diameter: 0.3

wellbore:
  diameter: 0.3
  casing: [{shoe_depth: 800, id: 0.445}]

fluid:
  model: reference
  density: 1297.6
  flow_rate: 600 gal/min
  friction_coefficient: 0.0125
  bit_nozzles: [18, 18, 10]

operation:
  wob: 20 kN
  rpm: 100

damping:
  modal: {ratio: 0.02, frequencies_hz: [0.2, 20]}

simulation:
  duration: 20.0
  dt: 0.001
  method: newmark
  output_interval: 0.01
  probes: [750, 1700]
  spin_up: 2.0
  summary_start: 10.0
  torque_on_bit:
    model: velocity-weakening
    static_friction: 0.8
    dynamic_friction: 0.5
    decay_rpm: 10
