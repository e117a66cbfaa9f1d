# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00040
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -997.07
    east_m: -815.29
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 39.272
  target:
    north_m: 1548.29
    east_m: 1266.02
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00040.csv
  avoidance: false
  adsb_out: true
