format: fisra-scenario/1
name: train-00002
description: 'generated: crossing, cooperative, conflict'
duration_s: 97.9
aircraft:
- id: uav1
  start:
    north_m: -795.46
    east_m: -683.75
    alt_m: 138.54
    airspeed_mps: 24.343
    heading_deg: 40.681
  target:
    north_m: 805.63
    east_m: 692.49
    alt_m: 138.54
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -477.09
    east_m: -1041.92
    alt_m: 152.37
    airspeed_mps: 23.512
    heading_deg: 66.224
  target:
    north_m: 617.16
    east_m: 1441.92
    alt_m: 152.37
  sensors:
  - radar
  - adsb
