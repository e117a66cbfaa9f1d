# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00185
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1119.55
    east_m: -520.77
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 24.946
  target:
    north_m: 1813.41
    east_m: 843.52
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00185.csv
  avoidance: false
  adsb_out: true
