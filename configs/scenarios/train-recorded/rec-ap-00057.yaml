# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-ap-00057
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1298.28
    east_m: 94.5
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 355.837
  target:
    north_m: 1994.72
    east_m: -145.19
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: D-KWFW
  track:
    file: rec-ap-00057.csv
  avoidance: false
  adsb_out: false
