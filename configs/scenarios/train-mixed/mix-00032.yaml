format: fisra-scenario/1
name: mix-00032
description: 'generated: overtaking, adsb vs avoids+adsb-out, conflict'
duration_s: 109.8
aircraft:
- id: uav1
  start:
    north_m: -18.25
    east_m: 1191.58
    alt_m: 249.51
    airspeed_mps: 21.576
    heading_deg: 270.877
  target:
    north_m: 24.38
    east_m: -1592.37
    alt_m: 249.51
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -224.53
    east_m: 1605.95
    alt_m: 228.79
    airspeed_mps: 29.966
    heading_deg: 279.038
  target:
    north_m: 279.37
    east_m: -1562.02
    alt_m: 228.79
  sensors:
  - radar
  - adsb
