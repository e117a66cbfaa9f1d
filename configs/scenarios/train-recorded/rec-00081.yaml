# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00081
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 986.03
    east_m: 5.64
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 180.328
  target:
    north_m: -1999.97
    east_m: -11.44
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00081.csv
  avoidance: false
  adsb_out: true
