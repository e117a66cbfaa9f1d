# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00103
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1164.19
    east_m: -214.32
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 10.431
  target:
    north_m: 1966.95
    east_m: 362.1
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00103.csv
  avoidance: false
  adsb_out: false
