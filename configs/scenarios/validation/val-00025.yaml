format: fisra-scenario/1
name: val-00025
description: 'generated: crossing, cooperative, conflict'
duration_s: 110.0
aircraft:
- id: uav1
  start:
    north_m: -485.95
    east_m: -1203.51
    alt_m: 169.13
    airspeed_mps: 24.441
    heading_deg: 68.012
  target:
    north_m: 585.25
    east_m: 1449.45
    alt_m: 169.13
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 309.67
    east_m: -1509.15
    alt_m: 175.13
    airspeed_mps: 29.965
    heading_deg: 102.573
  target:
    north_m: -267.79
    east_m: 1079.92
    alt_m: 175.13
  sensors:
  - radar
  - adsb
