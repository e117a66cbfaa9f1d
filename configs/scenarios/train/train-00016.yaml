format: fisra-scenario/1
name: train-00016
description: 'generated: vertical, cooperative, conflict'
duration_s: 85.5
aircraft:
- id: uav1
  start:
    north_m: -762.54
    east_m: 179.32
    alt_m: 133.1
    airspeed_mps: 21.8
    heading_deg: 346.766
  target:
    north_m: 1033.65
    east_m: -243.08
    alt_m: 133.1
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 396.44
    east_m: -604.25
    alt_m: 8.15
    airspeed_mps: 18.258
    heading_deg: 125.194
  target:
    north_m: -644.48
    east_m: 871.67
    alt_m: 239.2
  climb_max_mps: 2.652
  sensors:
  - radar
  - adsb
