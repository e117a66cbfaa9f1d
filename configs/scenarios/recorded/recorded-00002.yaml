# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: recorded-00002
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 874.31
    east_m: 843.86
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 223.985
  target:
    north_m: -1439.05
    east_m: -1388.93
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: recorded-00002.csv
  avoidance: false
  adsb_out: true
