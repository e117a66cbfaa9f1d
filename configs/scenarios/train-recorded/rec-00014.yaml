# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00014
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -236.93
    east_m: 1021.19
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 283.063
  target:
    north_m: 452.03
    east_m: -1948.25
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00014.csv
  avoidance: false
  adsb_out: true
