format: fisra-scenario/1
name: mix-00113
description: 'generated: vertical, radar vs avoids, conflict'
duration_s: 87.2
aircraft:
- id: uav1
  start:
    north_m: 522.92
    east_m: -892.37
    alt_m: 256.93
    airspeed_mps: 27.298
    heading_deg: 120.37
  target:
    north_m: -899.37
    east_m: 1534.79
    alt_m: 256.93
  sensors:
  - radar
- id: uav2
  start:
    north_m: 774.87
    east_m: 200.51
    alt_m: 140.76
    airspeed_mps: 20.634
    heading_deg: 194.979
  target:
    north_m: -1131.86
    east_m: -309.64
    alt_m: 369.74
  climb_max_mps: 2.82
  sensors:
  - adsb
  adsb_out: false
