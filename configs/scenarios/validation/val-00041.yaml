format: fisra-scenario/1
name: val-00041
description: 'generated: vertical, noncooperative, conflict'
duration_s: 94.9
aircraft:
- id: uav1
  start:
    north_m: -769.2
    east_m: 574.16
    alt_m: 255.23
    airspeed_mps: 21.709
    heading_deg: 323.261
  target:
    north_m: 1276.11
    east_m: -952.54
    alt_m: 255.23
  sensors:
  - radar
- id: uav2
  start:
    north_m: 281.28
    east_m: -1049.3
    alt_m: 149.78
    airspeed_mps: 25.127
    heading_deg: 110.24
  target:
    north_m: -553.65
    east_m: 1215.11
    alt_m: 346.79
  climb_max_mps: 2.289
  sensors:
  - radar
  avoidance: false
  adsb_out: false
