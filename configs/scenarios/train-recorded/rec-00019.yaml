# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00019
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1069.53
    east_m: -476.86
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 24.03
  target:
    north_m: 1826.66
    east_m: 814.44
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00019.csv
  avoidance: false
  adsb_out: false
