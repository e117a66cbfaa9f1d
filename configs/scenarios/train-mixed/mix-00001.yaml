format: fisra-scenario/1
name: mix-00001
description: 'generated: crossing, radar+adsb vs avoids, conflict'
duration_s: 109.8
aircraft:
- id: uav1
  start:
    north_m: 1022.2
    east_m: 928.22
    alt_m: 124.82
    airspeed_mps: 26.668
    heading_deg: 222.241
  target:
    north_m: -1145.8
    east_m: -1040.45
    alt_m: 124.82
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -950.01
    east_m: 888.97
    alt_m: 148.19
    airspeed_mps: 24.633
    heading_deg: 319.273
  target:
    north_m: 795.94
    east_m: -614.21
    alt_m: 148.19
  sensors:
  - radar
  adsb_out: false
