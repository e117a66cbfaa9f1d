# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00029
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -782.58
    east_m: 978.56
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 308.65
  target:
    north_m: 1249.12
    east_m: -1561.95
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00029.csv
  avoidance: false
  adsb_out: true
