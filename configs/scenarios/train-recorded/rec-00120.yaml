# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00120
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 816.56
    east_m: -539.89
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 146.528
  target:
    north_m: -1668.31
    east_m: 1103.06
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00120.csv
  avoidance: false
  adsb_out: true
