format: fisra-scenario/1
name: train-00002
description: 'generated: crossing, cooperative, conflict'
duration_s: 87.9
aircraft:
- id: uav1
  start:
    north_m: 790.32
    east_m: -452.13
    alt_m: 219.76
    airspeed_mps: 23.512
    heading_deg: 150.227
  target:
    north_m: -1424.67
    east_m: 815.02
    alt_m: 219.76
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -451.75
    east_m: -553.27
    alt_m: 225.41
    airspeed_mps: 18.748
    heading_deg: 56.225
  target:
    north_m: 1008.97
    east_m: 1630.76
    alt_m: 225.41
  sensors:
  - radar
  - adsb
