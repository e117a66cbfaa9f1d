# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00064
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 996.41
    east_m: -354.44
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 160.419
  target:
    north_m: -1884.33
    east_m: 670.29
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00064.csv
  avoidance: false
  adsb_out: false
