# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00088
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -910.27
    east_m: -208.44
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 12.898
  target:
    north_m: 1949.54
    east_m: 446.43
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00088.csv
  avoidance: false
  adsb_out: false
