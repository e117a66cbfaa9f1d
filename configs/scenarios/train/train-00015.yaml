format: fisra-scenario/1
name: train-00015
description: 'generated: head-on, cooperative, conflict'
duration_s: 100.0
aircraft:
- id: uav1
  start:
    north_m: 917.78
    east_m: 646.88
    alt_m: 161.66
    airspeed_mps: 25.808
    heading_deg: 215.178
  target:
    north_m: -845.2
    east_m: -595.73
    alt_m: 161.66
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -901.76
    east_m: -711.93
    alt_m: 151.07
    airspeed_mps: 25.278
    heading_deg: 39.871
  target:
    north_m: 1077.77
    east_m: 941.54
    alt_m: 151.07
  sensors:
  - radar
  - adsb
