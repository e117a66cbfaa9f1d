# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00038
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -413.98
    east_m: -926.72
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 65.929
  target:
    north_m: 815.74
    east_m: 1826.08
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00038.csv
  avoidance: false
  adsb_out: false
