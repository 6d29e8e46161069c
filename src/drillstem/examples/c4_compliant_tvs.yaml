name: C4 vibration-reduction tools — compliant TVS (5 kN·m/rad)
description: >
  Dissertation section 3.4.1. 1080 m drill pipe over 200 m collar (OD 0.216, ID 0.054), one
  stabilizer 100 m above the bit; steel 7850, E 210 GPa; mud 1298 kg/m³, C_f 0.0125, hole 0.31 m;
  100 rpm; 1 mm collar eccentricity so that every run has a lateral excitation. Probes at mid drill
  pipe (540 m) and mid collar (1180 m, which is also the stabilizer: no lateral motion there).
  As the TVS run but with a compliant torsional spring of 5 kN·m/rad (the printed 7200 kN·m/rad
  is thousands of times stiffer than the drill pipe above it and changes nothing measurable):
  this shows what such a tool does. WOB 90 kN, 600 gal/min, dynamic Herschel–Bulkley.

analysis:
  modes_per_type: 6

material:
  youngs_modulus: 2.1e11
  density: 7850
  poisson_ratio: 0.29

string:
  - {kind: drill_pipe, length: 1080, od: 0.127, id: 0.108, element_length: 20}
  - {kind: drill_collar, length: 167, od: 0.216, id: 0.054, element_length: 5, eccentricity: 0.001}
  - {kind: torsional_vibration_sub, length: 3, od: 0.216, id: 0.054, torsional_stiffness: 5.0e3, torsional_damping: 1.0e3}
  - {kind: drill_collar, length: 30, od: 0.216, id: 0.054, element_length: 5, eccentricity: 0.001}

stabilizers:
  - {distance_from_bit: 100}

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
  wob: 90 kN
  rpm: 100

damping:
  modal: {ratio: 0.02, frequencies_hz: [0.2, 20]}

simulation:
  duration: 20.0
  dt: 0.001
  method: newmark
  output_interval: 0.01
  probes: [540, 1180]
  spin_up: 2.0
  summary_start: 10.0
  torque_on_bit:
    model: velocity-weakening
    static_friction: 0.8
    dynamic_friction: 0.5
    decay_rpm: 10
