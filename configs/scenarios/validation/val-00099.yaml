format: fisra-scenario/1
name: val-00099
description: 'generated: vertical, cooperative, conflict'
duration_s: 103.8
aircraft:
- id: uav1
  start:
    north_m: 964.24
    east_m: -560.03
    alt_m: 126.5
    airspeed_mps: 22.247
    heading_deg: 149.852
  target:
    north_m: -1323.27
    east_m: 768.56
    alt_m: 126.5
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -475.37
    east_m: 1112.06
    alt_m: 208.46
    airspeed_mps: 24.918
    heading_deg: 296.478
  target:
    north_m: 632.76
    east_m: -1112.62
    alt_m: 76.39
  climb_max_mps: 1.253
  sensors:
  - radar
  - adsb
