# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00063
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -212.09
    east_m: -1009.62
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 78.136
  target:
    north_m: 411.17
    east_m: 1957.28
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00063.csv
  avoidance: false
  adsb_out: true
