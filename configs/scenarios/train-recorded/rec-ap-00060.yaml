# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00060
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 837.63
    east_m: -93.63
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 173.622
  target:
    north_m: -1987.62
    east_m: 222.18
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00060.csv
  avoidance: false
  adsb_out: true
