# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00117
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 409.23
    east_m: 1003.27
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 247.81
  target:
    north_m: -755.37
    east_m: -1851.87
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00117.csv
  avoidance: false
  adsb_out: true
