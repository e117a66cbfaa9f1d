# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00142
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1052.78
    east_m: 761.05
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 324.137
  target:
    north_m: 1620.84
    east_m: -1171.7
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00142.csv
  avoidance: false
  adsb_out: false
