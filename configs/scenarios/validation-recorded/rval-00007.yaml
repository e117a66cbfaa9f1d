# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00007
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -645.33
    east_m: 1088.33
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 300.666
  target:
    north_m: 1020.06
    east_m: -1720.31
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00007.csv
  avoidance: false
  adsb_out: true
