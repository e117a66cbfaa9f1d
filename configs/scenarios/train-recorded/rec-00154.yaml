# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00154
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 48.58
    east_m: -843.54
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 93.296
  target:
    north_m: -114.99
    east_m: 1996.69
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00154.csv
  avoidance: false
  adsb_out: false
