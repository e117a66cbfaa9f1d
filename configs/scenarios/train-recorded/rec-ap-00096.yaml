# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-ap-00096
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 865.3
    east_m: 449.64
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 207.458
  target:
    north_m: -1774.7
    east_m: -922.19
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: D-KWFW
  track:
    file: rec-ap-00096.csv
  avoidance: false
  adsb_out: false
