# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00061
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1123.6
    east_m: 87.91
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 184.474
  target:
    north_m: -1993.91
    east_m: -156.0
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00061.csv
  avoidance: false
  adsb_out: false
