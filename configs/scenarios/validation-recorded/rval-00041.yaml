# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00041
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 325.49
    east_m: -806.78
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 111.971
  target:
    north_m: -748.29
    east_m: 1854.74
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00041.csv
  avoidance: false
  adsb_out: true
