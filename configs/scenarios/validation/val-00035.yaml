format: fisra-scenario/1
name: val-00035
description: 'generated: crossing, radar vs avoids+adsb-out, conflict'
duration_s: 100.8
aircraft:
- id: uav1
  start:
    north_m: -1304.56
    east_m: 105.01
    alt_m: 130.99
    airspeed_mps: 27.764
    heading_deg: 355.398
  target:
    north_m: 1852.32
    east_m: -149.1
    alt_m: 130.99
  sensors:
  - radar
  adsb_out: false
- id: uav2
  start:
    north_m: -109.62
    east_m: 1128.55
    alt_m: 129.33
    airspeed_mps: 24.387
    heading_deg: 277.362
  target:
    north_m: 292.1
    east_m: -1980.81
    alt_m: 129.33
  sensors:
  - adsb
