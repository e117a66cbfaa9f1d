# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-ap-00085
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 94.01
    east_m: -876.65
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 96.121
  target:
    north_m: -213.24
    east_m: 1988.6
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: D-KWFW
  track:
    file: rec-ap-00085.csv
  avoidance: false
  adsb_out: true
