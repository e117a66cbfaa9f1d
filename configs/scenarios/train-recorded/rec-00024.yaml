# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00024
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -477.97
    east_m: -702.48
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 55.769
  target:
    north_m: 1125.07
    east_m: 1653.55
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00024.csv
  avoidance: false
  adsb_out: false
