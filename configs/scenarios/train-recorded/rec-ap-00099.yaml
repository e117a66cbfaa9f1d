# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00099
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -97.05
    east_m: 971.89
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 275.702
  target:
    north_m: 198.72
    east_m: -1990.1
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00099.csv
  avoidance: false
  adsb_out: true
