# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00020
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -322.65
    east_m: -1111.12
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 73.808
  target:
    north_m: 557.72
    east_m: 1920.66
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00020.csv
  avoidance: false
  adsb_out: false
