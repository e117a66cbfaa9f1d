# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00129
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -400.56
    east_m: 1040.49
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 291.055
  target:
    north_m: 718.53
    east_m: -1866.47
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00129.csv
  avoidance: false
  adsb_out: true
