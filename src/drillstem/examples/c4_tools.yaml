name: C4 vibration-reduction tools — TVS run
description: >
  Dissertation section 3.4.1. 1080 m drill pipe over 200 m collar (split 167 m + tool + 30 m),
  one stabilizer 100 m above the bit; steel 7850, E 210 GPa; mud 1298 kg/m³, C_f 0.0125, hole
  0.31 m; 100 rpm. The printed WOB of 150 kN buckles this BHA (buckling WOB ≈ 106 kN): this file
  runs the time-domain variant at 90 kN. The printed annular velocity of 5 m/s would need about
  0.3 m³/s; this realistic variant uses 600 gal/min with the dynamic Herschel–Bulkley model and
  the C6 Fann readings. A torsional vibration sub (7200 kN·m/rad) 3 m long with its lower end 30 m
  above the bit; a 1 mm collar eccentricity gives every run a lateral excitation. Probes at mid
  drill pipe (540 m) and mid collar (1180 m). See c4_ivs.yaml and c4_no_tool.yaml for the other
  two runs and c4_printed.yaml for the case as printed (buckled).

analysis:
  modes_per_type: 6

material:
  youngs_modulus: 2.1e11
  density: 7850
  poisson_ratio: 0.29

string:
  - {kind: drill_pipe, length: 1080, od: 0.127, id: 0.108, element_length: 20}
  - {kind: drill_collar, length: 167, od: 0.216, id: 0.054, element_length: 5, eccentricity: 0.001}
  - {kind: torsional_vibration_sub, length: 3, od: 0.216, id: 0.054,
     torsional_stiffness: 7.2e6, torsional_damping: 1.0e4}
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
  bit_nozzles: [18, 18, 18]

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
