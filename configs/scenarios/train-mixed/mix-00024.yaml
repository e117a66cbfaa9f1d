format: fisra-scenario/1
name: mix-00024
description: 'generated: converging, radar+adsb vs avoids+adsb-out/dark, conflict'
duration_s: 90.4
aircraft:
- id: uav1
  start:
    north_m: -797.68
    east_m: -558.28
    alt_m: 169.05
    airspeed_mps: 23.916
    heading_deg: 35.218
  target:
    north_m: 1415.63
    east_m: 1004.08
    alt_m: 169.05
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 612.95
    east_m: -906.95
    alt_m: 150.91
    airspeed_mps: 28.266
    heading_deg: 124.106
  target:
    north_m: -864.36
    east_m: 1274.57
    alt_m: 150.91
  sensors:
  - radar
  - adsb
- id: uav3
  start:
    north_m: 646.55
    east_m: 802.94
    alt_m: 155.2
    airspeed_mps: 28.023
    heading_deg: 231.771
  target:
    north_m: -666.49
    east_m: -863.9
    alt_m: 155.2
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: -1169.01
    east_m: 1400.26
    alt_m: 174.84
    airspeed_mps: 42.799
    heading_deg: 309.837
  target:
    north_m: 676.12
    east_m: -811.42
    alt_m: 174.84
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - adsb
  avoidance: false
  adsb_out: false
