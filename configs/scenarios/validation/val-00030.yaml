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
    north_m: 1108.35
    east_m: 187.15
    alt_m: 202.19
    airspeed_mps: 29.962
    heading_deg: 193.164
  target:
    north_m: -1291.34
    east_m: -374.11
    alt_m: 202.19
  sensors:
  - radar
  - adsb
