format: fisra-scenario/1
name: val-00087
description: 'generated: head-on, cooperative, conflict'
duration_s: 97.0
aircraft:
- id: uav1
  start:
    north_m: 947.06
    east_m: 740.79
    alt_m: 279.16
    airspeed_mps: 27.868
    heading_deg: 218.033
  target:
    north_m: -1194.98
    east_m: -934.72
    alt_m: 279.16
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -752.64
    east_m: -566.41
    alt_m: 264.36
    airspeed_mps: 19.601
    heading_deg: 41.609
  target:
    north_m: 1414.9
    east_m: 1358.6
    alt_m: 264.36
  sensors:
  - radar
  - adsb
