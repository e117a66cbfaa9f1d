format: fisra-scenario/1
name: train-00055
description: 'generated: head-on, radar vs dark, symmetric conflict'
duration_s: 85.7
aircraft:
- id: uav1
  start:
    north_m: -734.49
    east_m: 303.81
    alt_m: 142.42
    airspeed_mps: 21.571
    heading_deg: 337.529
  target:
    north_m: 1220.39
    east_m: -504.79
    alt_m: 142.42
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: 734.49
    east_m: -303.81
    alt_m: 142.42
    airspeed_mps: 21.571
    heading_deg: 157.529
  target:
    north_m: -1220.39
    east_m: 504.79
    alt_m: 142.42
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
