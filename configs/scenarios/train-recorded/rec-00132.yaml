# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00132
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -146.16
    east_m: -1069.84
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 82.221
  target:
    north_m: 270.72
    east_m: 1981.59
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00132.csv
  avoidance: false
  adsb_out: true
