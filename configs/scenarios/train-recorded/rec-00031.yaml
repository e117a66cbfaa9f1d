# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00031
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1276.28
    east_m: 294.16
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 192.979
  target:
    north_m: -1948.9
    east_m: -449.19
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00031.csv
  avoidance: false
  adsb_out: true
