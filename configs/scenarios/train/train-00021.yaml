format: fisra-scenario/1
name: train-00021
description: 'generated: crossing, adsb vs avoids, symmetric conflict'
duration_s: 89.1
aircraft:
- id: uav1
  start:
    north_m: 834.33
    east_m: -198.11
    alt_m: 235.23
    airspeed_mps: 21.168
    heading_deg: 166.642
  target:
    north_m: -1667.79
    east_m: 396.02
    alt_m: 235.23
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -340.97
    east_m: 786.82
    alt_m: 235.23
    airspeed_mps: 21.168
    heading_deg: 293.43
  target:
    north_m: 681.59
    east_m: -1572.83
    alt_m: 235.23
  sensors:
  - adsb
  adsb_out: false
