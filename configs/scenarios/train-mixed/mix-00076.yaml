format: fisra-scenario/1
name: mix-00076
description: 'generated: crossing, radar vs avoids+adsb-out, conflict'
duration_s: 85.5
aircraft:
- id: uav1
  start:
    north_m: -787.14
    east_m: -200.93
    alt_m: 154.42
    airspeed_mps: 21.135
    heading_deg: 14.32
  target:
    north_m: 1893.44
    east_m: 483.32
    alt_m: 154.42
  sensors:
  - radar
- id: uav2
  start:
    north_m: -707.29
    east_m: 296.89
    alt_m: 170.18
    airspeed_mps: 22.548
    heading_deg: 338.601
  target:
    north_m: 1361.18
    east_m: -513.69
    alt_m: 170.18
  sensors:
  - adsb
