format: fisra-scenario/1
name: train-00033
description: 'generated: vertical, adsb vs avoids, conflict'
duration_s: 105.5
aircraft:
- id: uav1
  start:
    north_m: 367.12
    east_m: -1093.65
    alt_m: 157.91
    airspeed_mps: 23.403
    heading_deg: 108.556
  target:
    north_m: -367.94
    east_m: 1096.09
    alt_m: 157.91
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -446.89
    east_m: -1303.79
    alt_m: 90.17
    airspeed_mps: 29.092
    heading_deg: 72.914
  target:
    north_m: 562.55
    east_m: 1980.37
    alt_m: 203.61
  climb_max_mps: 1.142
  sensors:
  - adsb
  adsb_out: false
