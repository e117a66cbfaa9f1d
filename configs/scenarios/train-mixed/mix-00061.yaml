format: fisra-scenario/1
name: mix-00061
description: 'generated: crossing, radar+adsb vs avoids, conflict'
duration_s: 102.9
aircraft:
- id: uav1
  start:
    north_m: -1274.77
    east_m: 527.43
    alt_m: 230.84
    airspeed_mps: 28.668
    heading_deg: 337.523
  target:
    north_m: 1695.56
    east_m: -701.53
    alt_m: 230.84
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -258.59
    east_m: 991.11
    alt_m: 245.4
    airspeed_mps: 23.325
    heading_deg: 286.265
  target:
    north_m: 353.58
    east_m: -1107.11
    alt_m: 245.4
  sensors:
  - radar
  - adsb
  adsb_out: false
