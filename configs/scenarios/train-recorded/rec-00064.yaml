# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00064
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 697.5
    east_m: 785.95
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 228.412
  target:
    north_m: -1327.54
    east_m: -1495.88
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00064.csv
  avoidance: false
  adsb_out: false
