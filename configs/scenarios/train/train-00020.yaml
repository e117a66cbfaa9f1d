format: fisra-scenario/1
name: train-00020
description: 'generated: head-on, cooperative, conflict'
duration_s: 97.0
aircraft:
- id: uav1
  start:
    north_m: -180.95
    east_m: 1023.56
    alt_m: 206.58
    airspeed_mps: 24.182
    heading_deg: 280.025
  target:
    north_m: 204.44
    east_m: -1156.45
    alt_m: 206.58
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 280.69
    east_m: -942.84
    alt_m: 220.51
    airspeed_mps: 21.644
    heading_deg: 108.065
  target:
    north_m: -485.36
    east_m: 1405.79
    alt_m: 220.51
  sensors:
  - radar
  - adsb
