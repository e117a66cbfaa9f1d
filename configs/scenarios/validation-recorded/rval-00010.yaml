# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00010
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 822.8
    east_m: 746.54
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 222.218
  target:
    north_m: -1481.19
    east_m: -1343.91
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00010.csv
  avoidance: false
  adsb_out: false
