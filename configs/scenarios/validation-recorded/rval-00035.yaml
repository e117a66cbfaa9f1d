# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00035
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -518.45
    east_m: -807.39
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 57.294
  target:
    north_m: 1080.64
    east_m: 1682.92
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00035.csv
  avoidance: false
  adsb_out: true
