format: fisra-scenario/1
name: mix-00012
description: 'generated: overtaking, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 102.9
aircraft:
- id: uav1
  start:
    north_m: -85.33
    east_m: 1060.71
    alt_m: 248.17
    airspeed_mps: 21.273
    heading_deg: 274.599
  target:
    north_m: 115.04
    east_m: -1429.98
    alt_m: 248.17
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 49.73
    east_m: 1503.0
    alt_m: 231.71
    airspeed_mps: 32.289
    heading_deg: 272.415
  target:
    north_m: 191.41
    east_m: -1856.56
    alt_m: 231.71
  sensors:
  - adsb
