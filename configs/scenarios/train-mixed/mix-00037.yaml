format: fisra-scenario/1
name: mix-00037
description: 'generated: overtaking, radar+adsb vs avoids, conflict'
duration_s: 102.4
aircraft:
- id: uav1
  start:
    north_m: 306.74
    east_m: -995.06
    alt_m: 181.03
    airspeed_mps: 21.538
    heading_deg: 107.133
  target:
    north_m: -294.82
    east_m: 956.37
    alt_m: 181.03
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 513.67
    east_m: -1494.56
    alt_m: 178.63
    airspeed_mps: 34.0
    heading_deg: 111.546
  target:
    north_m: -645.82
    east_m: 1442.09
    alt_m: 178.63
  sensors:
  - radar
  - adsb
  adsb_out: false
