# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: alone-00009
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 304.71
    east_m: 815.35
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 249.508
  target:
    north_m: -700.14
    east_m: -1873.45
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: alone-00009.csv
  avoidance: false
  adsb_out: true
