# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00057
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 564.53
    east_m: -850.31
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 123.581
  target:
    north_m: -1106.23
    east_m: 1666.21
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00057.csv
  avoidance: false
  adsb_out: false
