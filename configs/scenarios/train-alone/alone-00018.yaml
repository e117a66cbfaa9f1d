# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: alone-00018
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -190.2
    east_m: 958.3
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 281.226
  target:
    north_m: 389.37
    east_m: -1961.73
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: alone-00018.csv
  avoidance: false
  adsb_out: true
