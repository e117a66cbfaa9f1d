# manoeuvring firefighting T82 (a5035e) from calfire.json.gz
format: fisra-scenario/1
name: rec-00123
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 551.79
    east_m: 1121.89
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 243.81
  target:
    north_m: -882.7
    east_m: -1794.67
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T82
  track:
    file: rec-00123.csv
  avoidance: false
  adsb_out: false
