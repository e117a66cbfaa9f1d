format: fisra-scenario/1
name: mix-00065
description: 'generated: head-on, radar vs avoids, conflict'
duration_s: 100.1
aircraft:
- id: uav1
  start:
    north_m: 308.6
    east_m: -1271.02
    alt_m: 159.5
    airspeed_mps: 27.731
    heading_deg: 103.647
  target:
    north_m: -468.55
    east_m: 1929.76
    alt_m: 159.5
  sensors:
  - radar
- id: uav2
  start:
    north_m: -94.43
    east_m: 946.45
    alt_m: 161.18
    airspeed_mps: 18.608
    heading_deg: 279.731
  target:
    north_m: 282.02
    east_m: -1248.82
    alt_m: 161.18
  sensors:
  - radar
  - adsb
  adsb_out: false
