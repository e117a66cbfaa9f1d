# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00065
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 939.43
    east_m: -112.32
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 173.182
  target:
    north_m: -1985.86
    east_m: 237.43
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00065.csv
  avoidance: false
  adsb_out: false
