format: fisra-scenario/1
name: train-00053
description: 'generated: vertical, radar vs avoids, symmetric conflict'
duration_s: 90.7
aircraft:
- id: uav1
  start:
    north_m: 950.22
    east_m: -374.72
    alt_m: 151.93
    airspeed_mps: 24.791
    heading_deg: 158.478
  target:
    north_m: -1767.65
    east_m: 697.07
    alt_m: 151.93
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -674.8
    east_m: 766.81
    alt_m: 293.9
    airspeed_mps: 24.791
    heading_deg: 311.348
  target:
    north_m: 1255.29
    east_m: -1426.44
    alt_m: 60.0
  climb_max_mps: 2.8
  sensors:
  - radar
  adsb_out: false
