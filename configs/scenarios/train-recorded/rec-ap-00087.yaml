# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00087
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 821.49
    east_m: -902.71
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 132.303
  target:
    north_m: -1346.11
    east_m: 1479.19
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00087.csv
  avoidance: false
  adsb_out: true
