# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00071
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 33.27
    east_m: -935.94
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 92.036
  target:
    north_m: -71.06
    east_m: 1998.74
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00071.csv
  avoidance: false
  adsb_out: false
