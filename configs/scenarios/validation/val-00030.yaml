format: fisra-scenario/1
name: val-00030
description: 'generated: overtaking, cooperative, conflict'
duration_s: 86.1
aircraft:
- id: uav1
  start:
    north_m: 831.74
    east_m: 80.53
    alt_m: 225.18
    airspeed_mps: 21.582
    heading_deg: 185.53
  target:
    north_m: -1913.51
    east_m: -185.26
    alt_m: 225.18
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1039.2
    east_m: 146.37
    alt_m: 202.19
    airspeed_mps: 29.962
    heading_deg: 193.164
  target:
    north_m: -1360.5
    east_m: -414.89
    alt_m: 202.19
  sensors:
  - radar
  - adsb
