# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00015
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -143.11
    east_m: 1096.23
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 277.438
  target:
    north_m: 258.9
    east_m: -1983.17
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00015.csv
  avoidance: false
  adsb_out: true
