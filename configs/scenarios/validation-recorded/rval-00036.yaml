# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00036
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 113.12
    east_m: -1030.65
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 96.263
  target:
    north_m: -218.2
    east_m: 1988.06
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00036.csv
  avoidance: false
  adsb_out: true
