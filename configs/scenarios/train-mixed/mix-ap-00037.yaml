format: fisra-scenario/1
name: mix-ap-00037
description: 'generated: overtaking, radar+adsb vs avoids, conflict'
duration_s: 96.4
aircraft:
- id: uav1
  start:
    north_m: -609.29
    east_m: -753.13
    alt_m: 254.64
    airspeed_mps: 21.82
    heading_deg: 51.027
  target:
    north_m: 797.49
    east_m: 985.76
    alt_m: 254.64
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -1027.84
    east_m: -799.83
    alt_m: 248.41
    airspeed_mps: 34.0
    heading_deg: 41.415
  target:
    north_m: 1064.45
    east_m: 1045.73
    alt_m: 248.41
  sensors:
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
