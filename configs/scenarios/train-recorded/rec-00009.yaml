# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00009
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 705.58
    east_m: 501.82
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 215.421
  target:
    north_m: -1629.83
    east_m: -1159.16
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00009.csv
  avoidance: false
  adsb_out: true
