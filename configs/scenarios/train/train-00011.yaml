format: fisra-scenario/1
name: train-00011
description: 'generated: crossing, adsb vs dark, symmetric conflict'
duration_s: 101.3
aircraft:
- id: uav1
  start:
    north_m: -394.95
    east_m: -915.9
    alt_m: 217.04
    airspeed_mps: 19.876
    heading_deg: 66.673
  target:
    north_m: 548.68
    east_m: 1272.4
    alt_m: 217.04
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -814.91
    east_m: -575.14
    alt_m: 217.04
    airspeed_mps: 19.876
    heading_deg: 35.213
  target:
    north_m: 1132.1
    east_m: 799.0
    alt_m: 217.04
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
