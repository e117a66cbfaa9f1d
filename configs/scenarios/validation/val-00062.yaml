format: fisra-scenario/1
name: val-00062
description: 'generated: overtaking, radar+adsb vs adsb-out, conflict'
duration_s: 99.7
aircraft:
- id: uav1
  start:
    north_m: -466.46
    east_m: -831.94
    alt_m: 208.37
    airspeed_mps: 18.86
    heading_deg: 60.721
  target:
    north_m: 799.37
    east_m: 1425.69
    alt_m: 208.37
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -826.65
    east_m: -1140.0
    alt_m: 217.54
    airspeed_mps: 31.851
    heading_deg: 57.665
  target:
    north_m: 881.74
    east_m: 1558.78
    alt_m: 217.54
  sensors:
  - radar
  avoidance: false
