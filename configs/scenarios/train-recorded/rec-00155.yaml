# manoeuvring surveys N441FS (a54ee2) from texas.json.gz
format: fisra-scenario/1
name: rec-00155
description: 'recorded: surveys, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 657.87
    east_m: 915.5
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 234.299
  target:
    north_m: -1167.11
    east_m: -1624.15
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N441FS
  track:
    file: rec-00155.csv
  avoidance: false
  adsb_out: false
