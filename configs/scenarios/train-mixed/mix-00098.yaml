format: fisra-scenario/1
name: mix-00098
description: 'generated: vertical, radar+adsb vs adsb-out, conflict'
duration_s: 91.0
aircraft:
- id: uav1
  start:
    north_m: -480.82
    east_m: 686.54
    alt_m: 243.3
    airspeed_mps: 19.942
    heading_deg: 305.006
  target:
    north_m: 773.97
    east_m: -1105.11
    alt_m: 243.3
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 301.56
    east_m: -762.82
    alt_m: 333.5
    airspeed_mps: 18.542
    heading_deg: 113.535
  target:
    north_m: -767.8
    east_m: 1692.41
    alt_m: 165.56
  climb_max_mps: 1.943
  sensors:
  - adsb
  avoidance: false
