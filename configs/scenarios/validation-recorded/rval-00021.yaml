# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00021
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -43.18
    east_m: -1286.58
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 88.078
  target:
    north_m: 67.09
    east_m: 1998.87
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00021.csv
  avoidance: false
  adsb_out: false
