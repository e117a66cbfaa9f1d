# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00101
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -819.22
    east_m: 505.55
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 328.321
  target:
    north_m: 1702.01
    east_m: -1050.32
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00101.csv
  avoidance: false
  adsb_out: true
