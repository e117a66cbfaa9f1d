# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00016
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -339.5
    east_m: 1203.62
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 285.752
  target:
    north_m: 542.95
    east_m: -1924.89
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00016.csv
  avoidance: false
  adsb_out: false
