# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00030
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 113.36
    east_m: -1181.33
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 95.482
  target:
    north_m: -191.05
    east_m: 1990.85
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00030.csv
  avoidance: false
  adsb_out: false
