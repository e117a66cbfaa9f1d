# manoeuvring surveys N441FS (a54ee2) from texas.json.gz
format: fisra-scenario/1
name: rec-00062
description: 'recorded: surveys, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 57.17
    east_m: -1062.1
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 93.081
  target:
    north_m: -107.5
    east_m: 1997.11
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N441FS
  track:
    file: rec-00062.csv
  avoidance: false
  adsb_out: true
