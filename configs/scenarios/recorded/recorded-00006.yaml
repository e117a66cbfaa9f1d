# manoeuvring gliders G-CLPU (ddeeb6) from oxford_cambridge.json.gz
format: fisra-scenario/1
name: recorded-00006
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -999.42
    east_m: -647.5
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 32.938
  target:
    north_m: 1678.51
    east_m: 1087.47
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: G-CLPU
  track:
    file: recorded-00006.csv
  avoidance: false
  adsb_out: true
