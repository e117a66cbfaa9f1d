# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00047
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -970.11
    east_m: -320.61
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 18.288
  target:
    north_m: 1898.98
    east_m: 627.6
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00047.csv
  avoidance: false
  adsb_out: true
