# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00027
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -92.99
    east_m: -1174.28
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 85.472
  target:
    north_m: 157.88
    east_m: 1993.76
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00027.csv
  avoidance: false
  adsb_out: true
