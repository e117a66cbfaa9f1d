# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00239
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -438.6
    east_m: 886.52
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 296.323
  target:
    north_m: 886.88
    east_m: -1792.61
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00239.csv
  avoidance: false
  adsb_out: true
