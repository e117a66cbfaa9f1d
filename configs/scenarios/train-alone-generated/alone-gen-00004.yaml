format: fisra-scenario/1
name: alone-gen-00004
description: 'generated: crossing, adsb vs avoids+adsb-out, conflict'
duration_s: 102.8
aircraft:
- id: uav1
  start:
    north_m: 1256.75
    east_m: -88.29
    alt_m: 270.42
    airspeed_mps: 26.726
    heading_deg: 175.981
  target:
    north_m: -1510.99
    east_m: 106.15
    alt_m: 270.42
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 373.5
    east_m: -1276.83
    alt_m: 287.61
    airspeed_mps: 29.439
    heading_deg: 106.378
  target:
    north_m: -376.65
    east_m: 1275.53
    alt_m: 287.61
  sensors:
  - radar
  - adsb
