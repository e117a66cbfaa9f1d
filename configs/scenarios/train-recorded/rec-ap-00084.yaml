# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-ap-00084
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1005.48
    east_m: -758.54
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 142.969
  target:
    north_m: -1596.62
    east_m: 1204.5
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: D-KWFW
  track:
    file: rec-ap-00084.csv
  avoidance: false
  adsb_out: true
