format: fisra-scenario/1
name: val-00038
description: 'generated: head-on, cooperative, conflict'
duration_s: 101.8
aircraft:
- id: uav1
  start:
    north_m: 307.04
    east_m: -1306.77
    alt_m: 271.52
    airspeed_mps: 28.182
    heading_deg: 103.222
  target:
    north_m: -422.04
    east_m: 1796.25
    alt_m: 271.52
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -262.08
    east_m: 1093.04
    alt_m: 271.27
    airspeed_mps: 22.737
    heading_deg: 285.345
  target:
    north_m: 527.97
    east_m: -1785.95
    alt_m: 271.27
  sensors:
  - radar
  - adsb
