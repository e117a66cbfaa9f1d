# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00001
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1010.34
    east_m: 72.43
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 184.1
  target:
    north_m: -1994.88
    east_m: -143.01
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00001.csv
  avoidance: false
  adsb_out: false
