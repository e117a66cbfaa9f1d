# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00036
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1153.05
    east_m: -142.81
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 172.94
  target:
    north_m: -1984.83
    east_m: 245.83
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00036.csv
  avoidance: false
  adsb_out: false
