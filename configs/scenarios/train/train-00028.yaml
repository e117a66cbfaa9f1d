format: fisra-scenario/1
name: train-00028
description: 'generated: converging, radar-only, conflict'
duration_s: 87.4
aircraft:
- id: uav1
  start:
    north_m: -574.74
    east_m: 468.67
    alt_m: 188.65
    airspeed_mps: 18.242
    heading_deg: 319.927
  target:
    north_m: 885.86
    east_m: -760.09
    alt_m: 188.65
  sensors:
  - radar
- id: uav2
  start:
    north_m: -59.38
    east_m: -1011.99
    alt_m: 176.12
    airspeed_mps: 28.592
    heading_deg: 86.599
  target:
    north_m: 72.48
    east_m: 1206.88
    alt_m: 176.12
  sensors:
  - radar
- id: uav3
  start:
    north_m: 853.47
    east_m: 549.07
    alt_m: 193.11
    airspeed_mps: 28.482
    heading_deg: 212.344
  target:
    north_m: -951.96
    east_m: -594.2
    alt_m: 193.11
  sensors:
  - radar
