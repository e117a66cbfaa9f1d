# manoeuvring gliders G-CLPU (ddeeb6) from oxford_cambridge.json.gz
format: fisra-scenario/1
name: recorded-00005
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -696.48
    east_m: -1017.41
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 55.606
  target:
    north_m: 1129.76
    east_m: 1650.35
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: G-CLPU
  track:
    file: recorded-00005.csv
  avoidance: false
  adsb_out: true
