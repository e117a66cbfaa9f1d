format: fisra-scenario/1
name: train-00039
description: 'generated: converging, radar+adsb vs adsb-out/avoids+adsb-out/dark, symmetric conflict'
duration_s: 107.0
aircraft:
- id: uav1
  start:
    north_m: -586.04
    east_m: 1154.56
    alt_m: 173.44
    airspeed_mps: 27.438
    heading_deg: 296.912
  target:
    north_m: 477.44
    east_m: -940.59
    alt_m: 173.44
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -2238.15
    east_m: -1136.06
    alt_m: 173.44
    airspeed_mps: 49.136
    heading_deg: 26.912
  target:
    north_m: 940.59
    east_m: 477.44
    alt_m: 173.44
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 5.0
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: 586.04
    east_m: -1154.56
    alt_m: 173.44
    airspeed_mps: 27.438
    heading_deg: 116.912
  target:
    north_m: -477.44
    east_m: 940.59
    alt_m: 173.44
  sensors:
  - adsb
  avoidance: false
- id: uav4
  start:
    north_m: 1154.56
    east_m: 586.04
    alt_m: 173.44
    airspeed_mps: 27.438
    heading_deg: 206.912
  target:
    north_m: -940.59
    east_m: -477.44
    alt_m: 173.44
  sensors:
  - radar
  - adsb
