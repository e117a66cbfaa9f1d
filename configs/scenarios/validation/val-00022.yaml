format: fisra-scenario/1
name: val-00022
description: 'generated: converging, radar+adsb vs adsb-out/avoids+adsb-out, conflict'
duration_s: 87.8
aircraft:
- id: uav1
  start:
    north_m: -835.59
    east_m: 415.55
    alt_m: 153.94
    airspeed_mps: 23.753
    heading_deg: 333.005
  target:
    north_m: 1658.61
    east_m: -855.06
    alt_m: 153.94
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -204.56
    east_m: -1978.7
    alt_m: 140.26
    airspeed_mps: 56.826
    heading_deg: 84.108
  target:
    north_m: 173.25
    east_m: 1682.23
    alt_m: 140.26
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 887.01
    east_m: 624.16
    alt_m: 149.68
    airspeed_mps: 28.752
    heading_deg: 215.357
  target:
    north_m: -1452.61
    east_m: -1035.86
    alt_m: 149.68
  sensors:
  - adsb
