format: fisra-scenario/1
name: val-00067
description: 'generated: converging, radar-only, conflict'
duration_s: 99.6
aircraft:
- id: uav1
  start:
    north_m: -724.0
    east_m: 920.82
    alt_m: 211.32
    airspeed_mps: 25.743
    heading_deg: 306.876
  target:
    north_m: 919.88
    east_m: -1270.52
    alt_m: 211.32
  sensors:
  - radar
- id: uav2
  start:
    north_m: -650.78
    east_m: -872.76
    alt_m: 215.75
    airspeed_mps: 21.901
    heading_deg: 53.513
  target:
    north_m: 1119.65
    east_m: 1520.94
    alt_m: 215.75
  sensors:
  - radar
- id: uav3
  start:
    north_m: 940.33
    east_m: -748.97
    alt_m: 206.54
    airspeed_mps: 27.32
    heading_deg: 140.278
  target:
    north_m: -991.61
    east_m: 856.21
    alt_m: 206.54
  sensors:
  - radar
- id: uav4
  start:
    north_m: 843.94
    east_m: 1027.71
    alt_m: 207.87
    airspeed_mps: 29.675
    heading_deg: 230.435
  target:
    north_m: -1281.05
    east_m: -1544.13
    alt_m: 207.87
  sensors:
  - radar
