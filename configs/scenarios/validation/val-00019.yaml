format: fisra-scenario/1
name: val-00019
description: 'generated: crossing, adsb vs adsb-out, conflict'
duration_s: 103.3
aircraft:
- id: uav1
  start:
    north_m: 382.04
    east_m: 1194.98
    alt_m: 164.79
    airspeed_mps: 28.053
    heading_deg: 252.271
  target:
    north_m: -329.83
    east_m: -1031.68
    alt_m: 164.79
  sensors:
  - adsb
- id: uav2
  start:
    north_m: 948.26
    east_m: -719.86
    alt_m: 158.35
    airspeed_mps: 25.968
    heading_deg: 146.524
  target:
    north_m: -1405.19
    east_m: 836.43
    alt_m: 158.35
  sensors:
  - radar
  - adsb
  avoidance: false
