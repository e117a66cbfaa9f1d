format: fisra-scenario/1
name: val-00047
description: 'generated: converging, adsb vs dark, conflict'
duration_s: 99.9
aircraft:
- id: uav1
  start:
    north_m: -1234.41
    east_m: 156.61
    alt_m: 179.89
    airspeed_mps: 27.372
    heading_deg: 353.311
  target:
    north_m: 1591.69
    east_m: -174.83
    alt_m: 179.89
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -112.59
    east_m: -1096.99
    alt_m: 197.3
    airspeed_mps: 24.218
    heading_deg: 84.239
  target:
    north_m: 120.03
    east_m: 1208.88
    alt_m: 197.3
  sensors:
  - radar
  avoidance: false
  adsb_out: false
- id: uav3
  start:
    north_m: 917.25
    east_m: -422.4
    alt_m: 175.56
    airspeed_mps: 21.035
    heading_deg: 154.251
  target:
    north_m: -1321.49
    east_m: 657.41
    alt_m: 175.56
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
- id: uav4
  start:
    north_m: 462.89
    east_m: 1156.33
    alt_m: 180.4
    airspeed_mps: 27.338
    heading_deg: 248.174
  target:
    north_m: -587.98
    east_m: -1467.56
    alt_m: 180.4
  sensors:
  - radar
  - adsb
  avoidance: false
  adsb_out: false
