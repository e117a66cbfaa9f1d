format: fisra-scenario/1
name: train-00018
description: 'generated: head-on, cooperative, conflict'
duration_s: 100.5
aircraft:
- id: uav1
  start:
    north_m: -566.81
    east_m: -768.42
    alt_m: 160.0
    airspeed_mps: 18.784
    heading_deg: 53.586
  target:
    north_m: 719.1
    east_m: 974.87
    alt_m: 160.0
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 580.6
    east_m: 752.63
    alt_m: 182.35
    airspeed_mps: 18.626
    heading_deg: 235.241
  target:
    north_m: -609.73
    east_m: -962.67
    alt_m: 182.35
  sensors:
  - radar
  - adsb
