# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00048
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1065.24
    east_m: -658.1
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 148.292
  target:
    north_m: -1701.48
    east_m: 1051.17
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00048.csv
  avoidance: false
  adsb_out: true
