# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00016
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 912.98
    east_m: -9.93
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 179.377
  target:
    north_m: -1999.88
    east_m: 21.76
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00016.csv
  avoidance: false
  adsb_out: false
