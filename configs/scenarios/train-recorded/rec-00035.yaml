# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00035
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1079.66
    east_m: 638.53
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 329.399
  target:
    north_m: 1721.47
    east_m: -1018.11
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00035.csv
  avoidance: false
  adsb_out: true
