# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00019
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -415.53
    east_m: -1101.65
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 69.334
  target:
    north_m: 705.83
    east_m: 1871.31
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00019.csv
  avoidance: false
  adsb_out: false
