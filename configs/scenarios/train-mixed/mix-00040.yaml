format: fisra-scenario/1
name: mix-00040
description: 'generated: head-on, radar vs avoids+adsb-out, conflict'
duration_s: 90.9
aircraft:
- id: uav1
  start:
    north_m: -223.89
    east_m: -780.93
    alt_m: 217.46
    airspeed_mps: 18.479
    heading_deg: 74.003
  target:
    north_m: 483.64
    east_m: 1686.95
    alt_m: 217.46
  sensors:
  - radar
- id: uav2
  start:
    north_m: 386.13
    east_m: 757.64
    alt_m: 210.59
    airspeed_mps: 20.564
    heading_deg: 248.137
  target:
    north_m: -344.19
    east_m: -1062.49
    alt_m: 210.59
  sensors:
  - adsb
