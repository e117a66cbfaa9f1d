format: fisra-scenario/1
name: train-00038
description: 'generated: vertical, radar+adsb vs adsb-out, conflict'
duration_s: 88.2
aircraft:
- id: uav1
  start:
    north_m: 815.93
    east_m: -358.55
    alt_m: 276.08
    airspeed_mps: 22.722
    heading_deg: 156.278
  target:
    north_m: -1537.45
    east_m: 675.61
    alt_m: 276.08
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1471.86
    east_m: 1269.9
    alt_m: 115.26
    airspeed_mps: 55.081
    heading_deg: 322.111
  target:
    north_m: 1095.91
    east_m: -728.27
    alt_m: 423.27
  v_min_mps: 35.0
  v_max_mps: 65.0
  climb_max_mps: 3.68
  sensors:
  - radar
  avoidance: false
