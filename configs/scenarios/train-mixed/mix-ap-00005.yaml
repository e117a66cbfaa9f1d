format: fisra-scenario/1
name: mix-ap-00005
description: 'generated: head-on, radar vs avoids, conflict'
duration_s: 97.4
aircraft:
- id: uav1
  start:
    north_m: 1146.26
    east_m: 117.71
    alt_m: 132.35
    airspeed_mps: 28.065
    heading_deg: 185.863
  target:
    north_m: -1070.26
    east_m: -109.91
    alt_m: 132.35
  sensors:
  - radar
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -1064.71
    east_m: -93.01
    alt_m: 154.75
    airspeed_mps: 23.347
    heading_deg: 9.405
  target:
    north_m: 1722.93
    east_m: 368.72
    alt_m: 154.75
  sensors:
  - radar
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
