format: fisra-scenario/1
name: val-00047
description: 'generated: head-on, cooperative, conflict'
duration_s: 100.0
aircraft:
- id: uav1
  start:
    north_m: 929.33
    east_m: -437.45
    alt_m: 204.44
    airspeed_mps: 21.836
    heading_deg: 154.793
  target:
    north_m: -1169.66
    east_m: 550.58
    alt_m: 204.44
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -924.71
    east_m: 285.02
    alt_m: 200.48
    airspeed_mps: 19.866
    heading_deg: 343.356
  target:
    north_m: 1088.17
    east_m: -316.72
    alt_m: 200.48
  sensors:
  - radar
  - adsb
