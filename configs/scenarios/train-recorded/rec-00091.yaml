# manoeuvring firefighting T82 (a5035e) from calfire.json.gz
format: fisra-scenario/1
name: rec-00091
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 720.54
    east_m: 539.53
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 216.825
  target:
    north_m: -1600.94
    east_m: -1198.75
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T82
  track:
    file: rec-00091.csv
  avoidance: false
  adsb_out: false
