# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-ap-00092
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1125.64
    east_m: -491.14
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 23.573
  target:
    north_m: 1833.11
    east_m: 799.83
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: D-KWFW
  track:
    file: rec-ap-00092.csv
  avoidance: false
  adsb_out: false
