# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-ap-00048
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -955.09
    east_m: 478.22
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 333.403
  target:
    north_m: 1788.35
    east_m: -895.43
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: D-KWFW
  track:
    file: rec-ap-00048.csv
  avoidance: false
  adsb_out: false
