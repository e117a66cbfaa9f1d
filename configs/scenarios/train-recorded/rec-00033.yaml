# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00033
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1140.89
    east_m: -623.41
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 28.653
  target:
    north_m: 1755.07
    east_m: 959.02
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00033.csv
  avoidance: false
  adsb_out: false
