# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00049
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -701.87
    east_m: -882.0
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 51.488
  target:
    north_m: 1245.35
    east_m: 1564.96
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00049.csv
  avoidance: false
  adsb_out: true
