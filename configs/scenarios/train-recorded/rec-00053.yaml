# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00053
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 714.26
    east_m: -676.72
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 136.546
  target:
    north_m: -1451.85
    east_m: 1375.55
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00053.csv
  avoidance: false
  adsb_out: false
