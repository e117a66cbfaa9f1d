# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00098
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 152.55
    east_m: -1128.66
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 97.697
  target:
    north_m: -267.88
    east_m: 1981.98
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00098.csv
  avoidance: false
  adsb_out: true
