# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00013
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 681.36
    east_m: -762.76
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 131.774
  target:
    north_m: -1332.39
    east_m: 1491.56
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00013.csv
  avoidance: false
  adsb_out: true
