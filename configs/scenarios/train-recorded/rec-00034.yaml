# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00034
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 710.03
    east_m: -618.41
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 138.945
  target:
    north_m: -1508.17
    east_m: 1313.56
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00034.csv
  avoidance: false
  adsb_out: true
