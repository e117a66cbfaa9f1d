# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00005
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -259.68
    east_m: -1240.13
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 78.173
  target:
    north_m: 409.9
    east_m: 1957.54
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00005.csv
  avoidance: false
  adsb_out: true
