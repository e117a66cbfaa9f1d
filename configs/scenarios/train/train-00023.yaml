format: fisra-scenario/1
name: train-00023
description: 'generated: vertical, adsb vs dark, conflict'
duration_s: 92.8
aircraft:
- id: uav1
  start:
    north_m: 802.49
    east_m: 489.61
    alt_m: 160.83
    airspeed_mps: 21.922
    heading_deg: 211.388
  target:
    north_m: -1445.78
    east_m: -882.08
    alt_m: 160.83
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 961.91
    east_m: -302.77
    alt_m: 67.16
    airspeed_mps: 26.604
    heading_deg: 164.747
  target:
    north_m: -1572.4
    east_m: 388.31
    alt_m: 226.44
  climb_max_mps: 1.64
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
