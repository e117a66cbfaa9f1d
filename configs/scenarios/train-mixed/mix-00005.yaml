format: fisra-scenario/1
name: mix-00005
description: 'generated: head-on, radar vs avoids, conflict'
duration_s: 91.5
aircraft:
- id: uav1
  start:
    north_m: -967.72
    east_m: 405.13
    alt_m: 221.74
    airspeed_mps: 25.015
    heading_deg: 337.284
  target:
    north_m: 1824.52
    east_m: -763.82
    alt_m: 221.74
  sensors:
  - radar
- id: uav2
  start:
    north_m: 830.21
    east_m: -364.0
    alt_m: 244.32
    airspeed_mps: 22.966
    heading_deg: 158.894
  target:
    north_m: -988.23
    east_m: 337.88
    alt_m: 244.32
  sensors:
  - radar
  - adsb
  adsb_out: false
