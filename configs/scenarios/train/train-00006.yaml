format: fisra-scenario/1
name: train-00006
description: 'generated: crossing, cooperative, conflict'
duration_s: 91.1
aircraft:
- id: uav1
  start:
    north_m: 68.59
    east_m: -829.64
    alt_m: 161.1
    airspeed_mps: 19.544
    heading_deg: 94.726
  target:
    north_m: -117.08
    east_m: 1416.09
    alt_m: 161.1
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 793.01
    east_m: 494.96
    alt_m: 148.99
    airspeed_mps: 22.515
    heading_deg: 212.431
  target:
    north_m: -1397.44
    east_m: -896.82
    alt_m: 148.99
  sensors:
  - radar
  - adsb
