# manoeuvring gliders G-CLPU (ddeeb6) from oxford_cambridge.json.gz
format: fisra-scenario/1
name: recorded-00003
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 849.34
    east_m: 79.69
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 185.36
  target:
    north_m: -1991.25
    east_m: -186.83
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: G-CLPU
  track:
    file: recorded-00003.csv
  avoidance: false
  adsb_out: true
