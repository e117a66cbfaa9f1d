# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00225
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 158.82
    east_m: -929.97
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 99.691
  target:
    north_m: -336.68
    east_m: 1971.46
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00225.csv
  avoidance: false
  adsb_out: false
