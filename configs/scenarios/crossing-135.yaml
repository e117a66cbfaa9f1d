format: fisra-scenario/1
name: crossing-135
description: 'Two equipped UAVs crossing at 135 deg, meeting mid-way. Cooperative: radar and ADS-B.'
duration_s: 150
aircraft:
- id: uav1
  start:
    north_m: 0.0
    east_m: 0.0
    alt_m: 300
    airspeed_mps: 25
    heading_deg: 0
  target:
    north_m: 4000.0
    east_m: 0.0
    alt_m: 300
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: 3414.2
    east_m: -1414.2
    alt_m: 300
    airspeed_mps: 25
    heading_deg: 135
  target:
    north_m: 585.8
    east_m: 1414.2
    alt_m: 300
  sensors:
  - radar
  - adsb
