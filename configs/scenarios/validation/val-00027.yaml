format: fisra-scenario/1
name: val-00027
description: 'generated: crossing, cooperative, conflict'
duration_s: 101.2
aircraft:
- id: uav1
  start:
    north_m: -867.35
    east_m: 896.12
    alt_m: 135.07
    airspeed_mps: 26.103
    heading_deg: 314.065
  target:
    north_m: 1279.95
    east_m: -1322.42
    alt_m: 135.07
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1061.51
    east_m: 446.26
    alt_m: 151.53
    airspeed_mps: 24.844
    heading_deg: 337.33
  target:
    north_m: 1059.13
    east_m: -439.53
    alt_m: 151.53
  sensors:
  - radar
  - adsb
