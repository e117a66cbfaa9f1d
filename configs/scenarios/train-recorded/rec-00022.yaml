# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00022
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 707.62
    east_m: -886.07
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 128.611
  target:
    north_m: -1248.06
    east_m: 1562.8
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00022.csv
  avoidance: false
  adsb_out: true
