# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00090
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1148.3
    east_m: -316.14
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 164.607
  target:
    north_m: -1928.26
    east_m: 530.87
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00090.csv
  avoidance: false
  adsb_out: true
