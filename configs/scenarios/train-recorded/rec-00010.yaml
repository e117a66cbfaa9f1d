# straight calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-00010
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 225.25
    east_m: -813.83
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 105.471
  target:
    north_m: -533.5
    east_m: 1927.53
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: FCK211
  track:
    file: rec-00010.csv
  avoidance: false
  adsb_out: true
