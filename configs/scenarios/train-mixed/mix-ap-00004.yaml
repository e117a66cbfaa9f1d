format: fisra-scenario/1
name: mix-ap-00004
description: 'generated: converging, radar vs adsb-out/avoids+adsb-out, conflict'
duration_s: 105.1
aircraft:
- id: uav1
  start:
    north_m: 1087.81
    east_m: 79.15
    alt_m: 238.44
    airspeed_mps: 21.43
    heading_deg: 184.994
  target:
    north_m: -1156.25
    east_m: -116.95
    alt_m: 238.44
  sensors:
  - radar
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -708.5
    east_m: 803.51
    alt_m: 229.34
    airspeed_mps: 20.902
    heading_deg: 311.403
  target:
    north_m: 712.09
    east_m: -807.64
    alt_m: 229.34
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav3
  start:
    north_m: -713.38
    east_m: -1239.66
    alt_m: 230.21
    airspeed_mps: 29.87
    heading_deg: 60.411
  target:
    north_m: 804.75
    east_m: 1433.96
    alt_m: 230.21
  sensors:
  - radar
  - adsb
  avoidance: false
