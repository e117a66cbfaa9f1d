format: fisra-scenario/1
name: val-00040
description: 'generated: overtaking, cooperative, conflict'
duration_s: 94.4
aircraft:
- id: uav1
  start:
    north_m: 697.95
    east_m: 509.94
    alt_m: 161.47
    airspeed_mps: 18.606
    heading_deg: 216.152
  target:
    north_m: -1254.94
    east_m: -916.88
    alt_m: 161.47
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 1015.88
    east_m: 551.22
    alt_m: 157.9
    airspeed_mps: 30.044
    heading_deg: 210.838
  target:
    north_m: -1222.05
    east_m: -784.84
    alt_m: 157.9
  sensors:
  - radar
  - adsb
