# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00006
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 988.38
    east_m: 142.75
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 188.218
  target:
    north_m: -1979.46
    east_m: -285.89
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00006.csv
  avoidance: false
  adsb_out: false
