format: fisra-scenario/1
name: val-00029
description: 'generated: head-on, radar+adsb vs adsb-out, conflict'
duration_s: 95.4
aircraft:
- id: uav1
  start:
    north_m: 923.19
    east_m: -40.53
    alt_m: 214.74
    airspeed_mps: 20.524
    heading_deg: 177.486
  target:
    north_m: -1398.69
    east_m: 61.41
    alt_m: 214.74
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -2014.42
    east_m: -178.33
    alt_m: 216.52
    airspeed_mps: 45.113
    heading_deg: 6.917
  target:
    north_m: 1088.27
    east_m: 198.07
    alt_m: 216.52
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
