# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00039
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 851.92
    east_m: 119.14
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 187.961
  target:
    north_m: -1980.72
    east_m: -277.01
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00039.csv
  avoidance: false
  adsb_out: false
