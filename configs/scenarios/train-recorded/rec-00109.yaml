# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00109
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -266.26
    east_m: 820.93
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 287.97
  target:
    north_m: 617.03
    east_m: -1902.44
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00109.csv
  avoidance: false
  adsb_out: false
