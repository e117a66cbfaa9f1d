format: fisra-scenario/1
name: mix-ap-00009
description: 'generated: converging, adsb vs adsb-out/avoids, conflict'
duration_s: 105.7
aircraft:
- id: uav1
  start:
    north_m: -983.06
    east_m: 534.34
    alt_m: 146.11
    airspeed_mps: 20.931
    heading_deg: 332.567
  target:
    north_m: 1678.44
    east_m: -847.2
    alt_m: 146.11
  sensors:
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -581.7
    east_m: -1220.74
    alt_m: 122.97
    airspeed_mps: 25.705
    heading_deg: 64.696
  target:
    north_m: 753.09
    east_m: 1602.47
    alt_m: 122.97
  sensors:
  - radar
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav3
  start:
    north_m: 2421.97
    east_m: -1162.15
    alt_m: 122.63
    airspeed_mps: 58.521
    heading_deg: 153.593
  target:
    north_m: -1207.04
    east_m: 639.88
    alt_m: 122.63
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: 1330.78
    east_m: 2107.27
    alt_m: 139.59
    airspeed_mps: 48.796
    heading_deg: 237.699
  target:
    north_m: -565.88
    east_m: -892.86
    alt_m: 139.59
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
