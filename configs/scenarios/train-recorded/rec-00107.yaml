# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00107
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -799.17
    east_m: -353.88
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 23.884
  target:
    north_m: 1828.73
    east_m: 809.77
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00107.csv
  avoidance: false
  adsb_out: true
