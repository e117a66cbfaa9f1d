# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00002
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 903.49
    east_m: -732.02
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 140.985
  target:
    north_m: -1553.96
    east_m: 1259.05
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00002.csv
  avoidance: false
  adsb_out: false
