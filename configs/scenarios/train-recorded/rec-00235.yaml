# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00235
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -665.71
    east_m: 575.04
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 319.179
  target:
    north_m: 1513.52
    east_m: -1307.38
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00235.csv
  avoidance: false
  adsb_out: false
