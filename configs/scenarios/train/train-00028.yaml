format: fisra-scenario/1
name: train-00028
description: 'generated: vertical, radar vs avoids+adsb-out, conflict'
duration_s: 99.7
aircraft:
- id: uav1
  start:
    north_m: -1042.24
    east_m: -157.85
    alt_m: 200.37
    airspeed_mps: 23.192
    heading_deg: 8.612
  target:
    north_m: 1145.36
    east_m: 173.47
    alt_m: 200.37
  sensors:
  - radar
- id: uav2
  start:
    north_m: 675.11
    east_m: -640.09
    alt_m: 60.0
    airspeed_mps: 18.045
    heading_deg: 136.775
  target:
    north_m: -875.44
    east_m: 817.23
    alt_m: 281.04
  climb_max_mps: 2.017
  sensors:
  - adsb
