format: fisra-scenario/1
name: train-00051
description: 'generated: crossing, radar+adsb vs dark, conflict'
duration_s: 102.5
aircraft:
- id: uav1
  start:
    north_m: 432.21
    east_m: 1170.7
    alt_m: 129.19
    airspeed_mps: 25.833
    heading_deg: 249.736
  target:
    north_m: -604.14
    east_m: -1636.4
    alt_m: 129.19
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -1158.46
    east_m: 276.77
    alt_m: 135.02
    airspeed_mps: 22.929
    heading_deg: 350.609
  target:
    north_m: 1457.27
    east_m: -155.85
    alt_m: 135.02
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
