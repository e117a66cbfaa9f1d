format: fisra-scenario/1
name: mix-00102
description: 'generated: overtaking, radar vs adsb-out, conflict'
duration_s: 98.5
aircraft:
- id: uav1
  start:
    north_m: -325.77
    east_m: 928.42
    alt_m: 262.03
    airspeed_mps: 21.339
    heading_deg: 289.336
  target:
    north_m: 392.48
    east_m: -1118.53
    alt_m: 262.03
  sensors:
  - radar
- id: uav2
  start:
    north_m: -353.49
    east_m: 1237.93
    alt_m: 274.6
    airspeed_mps: 28.09
    heading_deg: 290.202
  target:
    north_m: 595.89
    east_m: -1342.11
    alt_m: 274.6
  sensors:
  - radar
  avoidance: false
