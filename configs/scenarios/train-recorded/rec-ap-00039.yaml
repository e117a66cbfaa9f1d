# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00039
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1035.46
    east_m: -609.73
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 30.492
  target:
    north_m: 1723.41
    east_m: 1014.82
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00039.csv
  avoidance: false
  adsb_out: false
