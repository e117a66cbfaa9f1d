# manoeuvring firefighting T82 (a5035e) from calfire.json.gz
format: fisra-scenario/1
name: rec-00006
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 622.51
    east_m: -990.23
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 122.155
  target:
    north_m: -1064.44
    east_m: 1693.21
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T82
  track:
    file: rec-00006.csv
  avoidance: false
  adsb_out: false
