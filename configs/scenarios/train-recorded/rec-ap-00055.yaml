# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00055
description: 'recorded: calibration, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 877.49
    east_m: -250.83
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 164.047
  target:
    north_m: -1922.98
    east_m: 549.68
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00055.csv
  avoidance: false
  adsb_out: false
