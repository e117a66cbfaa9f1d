format: fisra-scenario/1
name: train-00000
description: 'generated: head-on, radar+adsb vs avoids+adsb-out, symmetric conflict'
duration_s: 85.7
aircraft:
- id: uav1
  start:
    north_m: 192.37
    east_m: -781.18
    alt_m: 240.56
    airspeed_mps: 21.638
    heading_deg: 103.834
  target:
    north_m: -347.55
    east_m: 1411.33
    alt_m: 240.56
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -192.37
    east_m: 781.18
    alt_m: 240.56
    airspeed_mps: 21.638
    heading_deg: 283.834
  target:
    north_m: 347.55
    east_m: -1411.33
    alt_m: 240.56
  sensors:
  - radar
  - adsb
