# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00025
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 600.95
    east_m: 773.4
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 232.152
  target:
    north_m: -1227.14
    east_m: -1579.28
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00025.csv
  avoidance: false
  adsb_out: false
