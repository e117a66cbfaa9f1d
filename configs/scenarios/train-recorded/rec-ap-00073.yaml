# manoeuvring calibration FCK211 (3cce6f) from munich.json.gz
format: fisra-scenario/1
name: rec-ap-00073
description: 'recorded: calibration, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 596.61
    east_m: 909.08
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 236.724
  target:
    north_m: -1097.34
    east_m: -1672.07
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: FCK211
  track:
    file: rec-ap-00073.csv
  avoidance: false
  adsb_out: true
