# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00094
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1056.59
    east_m: 286.37
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 195.165
  target:
    north_m: -1930.36
    east_m: -523.19
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00094.csv
  avoidance: false
  adsb_out: true
