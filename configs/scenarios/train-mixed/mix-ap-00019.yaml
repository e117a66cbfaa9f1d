format: fisra-scenario/1
name: mix-ap-00019
description: 'generated: converging, radar vs adsb-out/dark, conflict'
duration_s: 89.6
aircraft:
- id: uav1
  start:
    north_m: -693.81
    east_m: 665.84
    alt_m: 157.94
    airspeed_mps: 24.836
    heading_deg: 317.737
  target:
    north_m: 1047.28
    east_m: -916.36
    alt_m: 157.94
  sensors:
  - radar
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -269.56
    east_m: -984.28
    alt_m: 151.83
    airspeed_mps: 27.137
    heading_deg: 74.536
  target:
    north_m: 361.27
    east_m: 1295.99
    alt_m: 151.83
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: 913.77
    east_m: 430.09
    alt_m: 159.02
    airspeed_mps: 28.028
    heading_deg: 205.81
  target:
    north_m: -1074.5
    east_m: -531.5
    alt_m: 159.02
  sensors:
  - adsb
  avoidance: false
