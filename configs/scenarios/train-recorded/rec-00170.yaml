# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00170
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -745.0
    east_m: 664.56
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 318.266
  target:
    north_m: 1492.49
    east_m: -1331.34
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00170.csv
  avoidance: false
  adsb_out: true
