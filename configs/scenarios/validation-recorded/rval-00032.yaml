# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00032
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -121.82
    east_m: -1037.73
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 83.305
  target:
    north_m: 233.17
    east_m: 1986.36
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00032.csv
  avoidance: false
  adsb_out: false
