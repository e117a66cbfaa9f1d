# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00119
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -376.62
    east_m: 1191.06
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 287.547
  target:
    north_m: 602.99
    east_m: -1906.94
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00119.csv
  avoidance: false
  adsb_out: true
