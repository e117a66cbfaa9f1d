# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00104
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -797.64
    east_m: -770.27
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 44.0
  target:
    north_m: 1438.68
    east_m: 1389.32
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00104.csv
  avoidance: false
  adsb_out: false
