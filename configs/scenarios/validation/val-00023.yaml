format: fisra-scenario/1
name: val-00023
description: 'generated: vertical, cooperative, conflict'
duration_s: 106.9
aircraft:
- id: uav1
  start:
    north_m: -792.95
    east_m: -1035.37
    alt_m: 152.29
    airspeed_mps: 26.979
    heading_deg: 52.553
  target:
    north_m: 763.37
    east_m: 996.75
    alt_m: 152.29
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 626.79
    east_m: -1283.37
    alt_m: 348.17
    airspeed_mps: 28.571
    heading_deg: 118.128
  target:
    north_m: -556.54
    east_m: 930.23
    alt_m: 38.65
  climb_max_mps: 2.841
  sensors:
  - radar
  - adsb
