format: fisra-scenario/1
name: val-00004
description: 'generated: crossing, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 92.6
aircraft:
- id: uav1
  start:
    north_m: 944.94
    east_m: -230.82
    alt_m: 218.13
    airspeed_mps: 24.756
    heading_deg: 166.273
  target:
    north_m: -1033.63
    east_m: 252.49
    alt_m: 218.13
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 454.32
    east_m: -922.9
    alt_m: 238.61
    airspeed_mps: 27.248
    heading_deg: 117.005
  target:
    north_m: -564.84
    east_m: 1076.88
    alt_m: 238.61
  sensors:
  - radar
  - adsb
