# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00138
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 221.93
    east_m: 1199.94
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 259.522
  target:
    north_m: -363.73
    east_m: -1966.65
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00138.csv
  avoidance: false
  adsb_out: true
