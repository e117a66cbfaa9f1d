format: fisra-scenario/1
name: train-00014
description: 'generated: converging, radar+adsb vs adsb-out, conflict'
duration_s: 109.2
aircraft:
- id: uav1
  start:
    north_m: -952.54
    east_m: 809.42
    alt_m: 185.79
    airspeed_mps: 22.791
    heading_deg: 320.198
  target:
    north_m: 1503.77
    east_m: -1237.25
    alt_m: 185.79
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -141.08
    east_m: -1067.74
    alt_m: 180.25
    airspeed_mps: 18.626
    heading_deg: 82.223
  target:
    north_m: 169.55
    east_m: 1206.68
    alt_m: 180.25
  sensors:
  - radar
  avoidance: false
- id: uav3
  start:
    north_m: 1187.62
    east_m: 250.99
    alt_m: 178.38
    airspeed_mps: 22.39
    heading_deg: 190.511
  target:
    north_m: -1008.65
    east_m: -156.5
    alt_m: 178.38
  sensors:
  - radar
  - adsb
  avoidance: false
