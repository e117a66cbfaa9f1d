format: fisra-scenario/1
name: mix-00084
description: 'generated: converging, radar+adsb vs avoids+adsb-out/dark, conflict'
duration_s: 93.0
aircraft:
- id: uav1
  start:
    north_m: 835.98
    east_m: 751.36
    alt_m: 116.76
    airspeed_mps: 26.91
    heading_deg: 223.715
  target:
    north_m: -1291.11
    east_m: -1282.42
    alt_m: 116.76
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -748.97
    east_m: 439.33
    alt_m: 111.83
    airspeed_mps: 20.147
    heading_deg: 329.196
  target:
    north_m: 1336.96
    east_m: -804.35
    alt_m: 111.83
  sensors:
  - radar
- id: uav3
  start:
    north_m: 22.76
    east_m: -1016.89
    alt_m: 124.98
    airspeed_mps: 26.171
    heading_deg: 92.102
  target:
    north_m: -61.04
    east_m: 1266.06
    alt_m: 124.98
  sensors:
  - radar
  avoidance: false
  adsb_out: false
