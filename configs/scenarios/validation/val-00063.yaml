format: fisra-scenario/1
name: val-00063
description: 'generated: overtaking, cooperative, conflict'
duration_s: 107.1
aircraft:
- id: uav1
  start:
    north_m: -947.06
    east_m: -574.53
    alt_m: 201.49
    airspeed_mps: 20.93
    heading_deg: 31.243
  target:
    north_m: 1004.27
    east_m: 609.23
    alt_m: 201.49
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1363.17
    east_m: -635.99
    alt_m: 222.51
    airspeed_mps: 31.949
    heading_deg: 25.016
  target:
    north_m: 1216.78
    east_m: 567.95
    alt_m: 222.51
  sensors:
  - radar
  - adsb
