format: fisra-scenario/1
name: mix-00072
description: 'generated: overtaking, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 103.1
aircraft:
- id: uav1
  start:
    north_m: 875.51
    east_m: 531.98
    alt_m: 147.04
    airspeed_mps: 20.085
    heading_deg: 211.284
  target:
    north_m: -1035.53
    east_m: -629.2
    alt_m: 147.04
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 1276.85
    east_m: 608.07
    alt_m: 170.4
    airspeed_mps: 30.387
    heading_deg: 206.035
  target:
    north_m: -1499.48
    east_m: -748.16
    alt_m: 170.4
  sensors:
  - radar
