format: fisra-scenario/1
name: train-00033
description: 'generated: crossing, cooperative, conflict'
duration_s: 97.4
aircraft:
- id: uav1
  start:
    north_m: -720.0
    east_m: 645.0
    alt_m: 153.04
    airspeed_mps: 20.794
    heading_deg: 318.145
  target:
    north_m: 1105.21
    east_m: -990.09
    alt_m: 153.04
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 334.29
    east_m: -1166.3
    alt_m: 171.58
    airspeed_mps: 26.706
    heading_deg: 108.379
  target:
    north_m: -607.38
    east_m: 1667.98
    alt_m: 171.58
  sensors:
  - radar
  - adsb
