# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00178
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1034.71
    east_m: 635.96
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 328.424
  target:
    north_m: 1703.9
    east_m: -1047.25
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00178.csv
  avoidance: false
  adsb_out: false
