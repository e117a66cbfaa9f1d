# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00003
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -799.33
    east_m: 335.83
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 337.211
  target:
    north_m: 1843.87
    east_m: -774.69
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00003.csv
  avoidance: false
  adsb_out: false
