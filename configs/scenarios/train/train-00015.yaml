format: fisra-scenario/1
name: train-00015
description: 'generated: head-on, cooperative, conflict'
duration_s: 87.0
aircraft:
- id: uav1
  start:
    north_m: 550.76
    east_m: -488.51
    alt_m: 154.63
    airspeed_mps: 18.258
    heading_deg: 138.428
  target:
    north_m: -794.39
    east_m: 704.6
    alt_m: 154.63
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -651.31
    east_m: 725.1
    alt_m: 152.79
    airspeed_mps: 27.915
    heading_deg: 314.856
  target:
    north_m: 805.08
    east_m: -738.62
    alt_m: 152.79
  sensors:
  - radar
  - adsb
