# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00169
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 932.19
    east_m: 583.54
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 212.046
  target:
    north_m: -1695.24
    east_m: -1061.21
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00169.csv
  avoidance: false
  adsb_out: true
