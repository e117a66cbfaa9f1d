# manoeuvring gliders G-CLPU (ddeeb6) from oxford_cambridge.json.gz
format: fisra-scenario/1
name: recorded-00000
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 292.75
    east_m: -897.8
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 108.06
  target:
    north_m: -620.02
    east_m: 1901.47
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: G-CLPU
  track:
    file: recorded-00000.csv
  avoidance: false
  adsb_out: true
