format: fisra-scenario/1
name: val-00005
description: 'generated: crossing, adsb vs adsb-out, conflict'
duration_s: 87.2
aircraft:
- id: uav1
  start:
    north_m: -994.31
    east_m: 346.7
    alt_m: 160.79
    airspeed_mps: 27.888
    heading_deg: 340.777
  target:
    north_m: 1692.51
    east_m: -590.15
    alt_m: 160.79
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 807.04
    east_m: 355.42
    alt_m: 155.07
    airspeed_mps: 24.561
    heading_deg: 208.135
  target:
    north_m: -1236.65
    east_m: -737.43
    alt_m: 155.07
  sensors:
  - adsb
  avoidance: false
