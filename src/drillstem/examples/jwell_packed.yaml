name: J-well directional, packed BHA
description: >
  Packed (holding) BHA variant of the J-well, for the contact statics: full-gauge stabilizers at 1.5, 10 and
  20 m above the bit.
  A J-type directional well: vertical to 600 m, a 3°/30 m build to 45° (600–1050 m MD), a 45°
  tangent to 3000 m MD at azimuth 135°. Survey in jwell_survey.csv (feet, with a units row).
  9 5/8 in casing (ID 8.681 in) to 1500 m, 8 1/2 in open hole below. 5 in 19.5 lb/ft drill pipe
  and 5 in heavy-weight pipe with their tool joints, 6 1/2 in collars, a PDC bit; 1200 kg/m³ mud.
  Friction 0.20 cased, 0.30 open hole.

string:
  - {kind: drill_pipe, length: 2575 m, od: 5 in, id: 4.276 in, tool_joint: {od: 6.625 in, length: 0.45 m}}
  - {kind: heavy_weight_drill_pipe, length: 275 m, od: 5 in, id: 3 in, tool_joint: {od: 6.5 in, length: 0.45 m}}
  - {kind: drill_collar, length: 150 m, od: 6.5 in, id: 2.8125 in}

stabilizers:
  - {distance_from_bit: 1.5, name: near-bit}
  - {distance_from_bit: 10, name: string stabilizer 1}
  - {distance_from_bit: 20, name: string stabilizer 2}

bit:
  diameter: 8.5 in
  type: pdc
  blades: 6

wellbore:
  diameter: 8.5 in
  casing:
    - {shoe_depth: 1500 m, id: 8.681 in}
  survey_file: jwell_survey.csv
  contact:
    friction: {cased: 0.20, open: 0.30}

fluid:
  density: 1200 kg/m**3

operation:
  wob: 100 kN
  rpm: 120
  bit_torque: 6 kN*m

sweep:
  depths: {start: 1000, stop: 3000, step: 100}
  margin: 0.1
