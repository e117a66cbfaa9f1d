# manoeuvring firefighting T82 (a5035e) from calfire.json.gz
format: fisra-scenario/1
name: alone-00000
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 772.21
    east_m: 372.89
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 205.775
  target:
    north_m: -1801.02
    east_m: -869.68
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T82
  track:
    file: alone-00000.csv
  avoidance: false
  adsb_out: true
