# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00074
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -746.68
    east_m: -1023.45
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 53.887
  target:
    north_m: 1178.77
    east_m: 1615.7
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00074.csv
  avoidance: false
  adsb_out: true
