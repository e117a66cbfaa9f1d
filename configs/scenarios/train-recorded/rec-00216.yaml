# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00216
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 930.86
    east_m: -33.61
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 177.932
  target:
    north_m: -1998.7
    east_m: 72.17
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00216.csv
  avoidance: false
  adsb_out: false
