format: fisra-scenario/1
name: val-00065
description: 'generated: crossing, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 109.9
aircraft:
- id: uav1
  start:
    north_m: -1348.86
    east_m: 70.15
    alt_m: 190.5
    airspeed_mps: 26.535
    heading_deg: 357.023
  target:
    north_m: 1338.57
    east_m: -69.61
    alt_m: 190.5
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -732.17
    east_m: 780.67
    alt_m: 200.46
    airspeed_mps: 20.154
    heading_deg: 314.329
  target:
    north_m: 769.79
    east_m: -756.89
    alt_m: 200.46
  sensors:
  - radar
  - adsb
