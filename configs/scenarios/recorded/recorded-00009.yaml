# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: recorded-00009
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -844.76
    east_m: -587.42
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 34.813
  target:
    north_m: 1642.03
    east_m: 1141.81
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: recorded-00009.csv
  avoidance: false
  adsb_out: true
