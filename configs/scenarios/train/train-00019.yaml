format: fisra-scenario/1
name: train-00019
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
    north_m: 503.07
    east_m: 808.96
    alt_m: 182.35
    airspeed_mps: 18.626
    heading_deg: 235.241
  target:
    north_m: -687.25
    east_m: -906.35
    alt_m: 182.35
  sensors:
  - radar
  - adsb
