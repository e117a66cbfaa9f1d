# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00010
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -75.52
    east_m: -1293.84
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 86.66
  target:
    north_m: 116.54
    east_m: 1996.6
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00010.csv
  avoidance: false
  adsb_out: false
