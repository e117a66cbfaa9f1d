# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00137
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -362.16
    east_m: -1054.26
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 71.041
  target:
    north_m: 649.77
    east_m: 1891.51
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00137.csv
  avoidance: false
  adsb_out: false
