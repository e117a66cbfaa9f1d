format: fisra-scenario/1
name: train-00008
description: 'generated: vertical, adsb vs avoids+adsb-out, conflict'
duration_s: 92.1
aircraft:
- id: uav1
  start:
    north_m: 756.97
    east_m: -514.42
    alt_m: 239.71
    airspeed_mps: 21.642
    heading_deg: 145.801
  target:
    north_m: -1328.04
    east_m: 902.51
    alt_m: 239.71
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -1049.48
    east_m: 621.53
    alt_m: 365.85
    airspeed_mps: 29.988
    heading_deg: 331.859
  target:
    north_m: 1619.83
    east_m: -806.22
    alt_m: 131.79
  climb_max_mps: 2.698
  sensors:
  - adsb
