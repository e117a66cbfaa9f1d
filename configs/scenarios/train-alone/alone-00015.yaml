# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: alone-00015
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -207.71
    east_m: -819.16
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 75.772
  target:
    north_m: 491.58
    east_m: 1938.65
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: alone-00015.csv
  avoidance: false
  adsb_out: true
