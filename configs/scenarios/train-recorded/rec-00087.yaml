# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00087
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -759.55
    east_m: -513.91
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 34.082
  target:
    north_m: 1656.47
    east_m: 1120.76
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00087.csv
  avoidance: false
  adsb_out: true
