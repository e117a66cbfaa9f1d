format: fisra-scenario/1
name: mix-00055
description: 'generated: head-on, radar vs dark, conflict'
duration_s: 101.3
aircraft:
- id: uav1
  start:
    north_m: 439.61
    east_m: -1011.08
    alt_m: 170.22
    airspeed_mps: 24.196
    heading_deg: 113.499
  target:
    north_m: -434.29
    east_m: 998.85
    alt_m: 170.22
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -247.7
    east_m: 1074.03
    alt_m: 154.81
    airspeed_mps: 22.868
    heading_deg: 286.962
  target:
    north_m: 513.51
    east_m: -1421.7
    alt_m: 154.81
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
