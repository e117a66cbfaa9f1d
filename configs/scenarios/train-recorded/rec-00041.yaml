# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00041
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1107.36
    east_m: 131.59
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 186.777
  target:
    north_m: -1986.03
    east_m: -236.01
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00041.csv
  avoidance: false
  adsb_out: true
