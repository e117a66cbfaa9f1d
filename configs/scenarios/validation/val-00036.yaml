format: fisra-scenario/1
name: val-00036
description: 'generated: converging, radar+adsb vs adsb-out, conflict'
duration_s: 103.1
aircraft:
- id: uav1
  start:
    north_m: -599.57
    east_m: 1111.48
    alt_m: 266.82
    airspeed_mps: 27.491
    heading_deg: 298.317
  target:
    north_m: 614.12
    east_m: -1141.02
    alt_m: 266.82
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -561.21
    east_m: -996.6
    alt_m: 271.62
    airspeed_mps: 24.703
    heading_deg: 60.638
  target:
    north_m: 512.78
    east_m: 912.37
    alt_m: 271.62
  sensors:
  - radar
  - adsb
  avoidance: false
- id: uav3
  start:
    north_m: 1180.57
    east_m: 201.14
    alt_m: 257.5
    airspeed_mps: 23.95
    heading_deg: 189.633
  target:
    north_m: -1871.8
    east_m: -316.96
    alt_m: 257.5
  sensors:
  - radar
  avoidance: false
