format: fisra-scenario/1
name: mix-00021
description: 'generated: crossing, adsb vs avoids, conflict'
duration_s: 98.0
aircraft:
- id: uav1
  start:
    north_m: -962.94
    east_m: -430.52
    alt_m: 149.04
    airspeed_mps: 23.209
    heading_deg: 24.089
  target:
    north_m: 1383.97
    east_m: 618.76
    alt_m: 149.04
  sensors:
  - adsb
- id: uav2
  start:
    north_m: -261.48
    east_m: 1007.02
    alt_m: 159.93
    airspeed_mps: 24.925
    heading_deg: 287.755
  target:
    north_m: 463.25
    east_m: -1256.29
    alt_m: 159.93
  sensors:
  - radar
  adsb_out: false
