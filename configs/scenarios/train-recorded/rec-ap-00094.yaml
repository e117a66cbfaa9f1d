# manoeuvring surveys N441FS (a54ee2) from texas.json.gz
format: fisra-scenario/1
name: rec-ap-00094
description: 'recorded: surveys, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 923.16
    east_m: 810.38
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 221.278
  target:
    north_m: -1503.04
    east_m: -1319.42
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N441FS
  track:
    file: rec-ap-00094.csv
  avoidance: false
  adsb_out: false
