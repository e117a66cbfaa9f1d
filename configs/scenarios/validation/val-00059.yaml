format: fisra-scenario/1
name: val-00059
description: 'generated: head-on, noncooperative, conflict'
duration_s: 87.0
aircraft:
- id: uav1
  start:
    north_m: -1098.08
    east_m: 202.24
    alt_m: 277.35
    airspeed_mps: 29.837
    heading_deg: 349.564
  target:
    north_m: 1805.21
    east_m: -332.47
    alt_m: 277.35
  sensors:
  - radar
- id: uav2
  start:
    north_m: 783.57
    east_m: -338.54
    alt_m: 270.41
    airspeed_mps: 21.61
    heading_deg: 163.812
  target:
    north_m: -1702.2
    east_m: 383.09
    alt_m: 270.41
  sensors:
  - radar
  avoidance: false
  adsb_out: false
