format: fisra-scenario/1
name: val-00056
description: 'generated: head-on, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 94.2
aircraft:
- id: uav1
  start:
    north_m: 880.1
    east_m: 74.15
    alt_m: 216.18
    airspeed_mps: 19.302
    heading_deg: 184.816
  target:
    north_m: -1713.44
    east_m: -144.35
    alt_m: 216.18
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: -1254.35
    east_m: -63.35
    alt_m: 233.05
    airspeed_mps: 29.464
    heading_deg: 8.255
  target:
    north_m: 1871.72
    east_m: 390.2
    alt_m: 233.05
  sensors:
  - adsb
