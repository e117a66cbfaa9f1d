format: fisra-scenario/1
name: val-00081
description: 'generated: head-on, cooperative, conflict'
duration_s: 87.5
aircraft:
- id: uav1
  start:
    north_m: -689.59
    east_m: 749.27
    alt_m: 145.65
    airspeed_mps: 29.746
    heading_deg: 312.625
  target:
    north_m: 686.26
    east_m: -745.64
    alt_m: 145.65
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 686.63
    east_m: -802.06
    alt_m: 165.4
    airspeed_mps: 28.049
    heading_deg: 134.595
  target:
    north_m: -1230.76
    east_m: 1142.61
    alt_m: 165.4
  sensors:
  - radar
  - adsb
