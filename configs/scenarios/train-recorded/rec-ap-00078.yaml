# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00078
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -551.7
    east_m: 773.15
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 305.511
  target:
    north_m: 1161.72
    east_m: -1628.01
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00078.csv
  avoidance: false
  adsb_out: false
