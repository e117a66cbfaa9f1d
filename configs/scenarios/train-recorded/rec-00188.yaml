# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00188
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -864.93
    east_m: 557.47
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 327.197
  target:
    north_m: 1681.08
    east_m: -1083.5
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00188.csv
  avoidance: false
  adsb_out: true
