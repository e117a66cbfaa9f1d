# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00136
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -791.09
    east_m: 508.08
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 327.289
  target:
    north_m: 1682.82
    east_m: -1080.8
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00136.csv
  avoidance: false
  adsb_out: false
