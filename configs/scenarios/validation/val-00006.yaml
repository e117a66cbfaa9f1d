format: fisra-scenario/1
name: val-00006
description: 'generated: head-on, cooperative, conflict'
duration_s: 96.0
aircraft:
- id: uav1
  start:
    north_m: 752.1
    east_m: -479.74
    alt_m: 168.37
    airspeed_mps: 18.713
    heading_deg: 147.468
  target:
    north_m: -1317.77
    east_m: 840.55
    alt_m: 168.37
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -834.99
    east_m: 443.69
    alt_m: 157.64
    airspeed_mps: 20.509
    heading_deg: 336.465
  target:
    north_m: 1657.97
    east_m: -642.07
    alt_m: 157.64
  sensors:
  - radar
  - adsb
