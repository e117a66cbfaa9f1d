# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00046
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 837.55
    east_m: -941.9
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 131.644
  target:
    north_m: -1329.0
    east_m: 1494.58
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00046.csv
  avoidance: false
  adsb_out: false
