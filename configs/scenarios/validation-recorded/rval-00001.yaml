# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00001
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -649.25
    east_m: -894.36
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 54.022
  target:
    north_m: 1174.94
    east_m: 1618.49
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00001.csv
  avoidance: false
  adsb_out: false
