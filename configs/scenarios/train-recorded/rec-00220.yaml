# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00220
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1047.78
    east_m: 443.66
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 202.949
  target:
    north_m: -1841.7
    east_m: -779.82
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00220.csv
  avoidance: false
  adsb_out: false
