# manoeuvring firefighting T73 (a53d70) from calfire.json.gz
format: fisra-scenario/1
name: rec-00127
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -690.3
    east_m: 695.57
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 314.782
  target:
    north_m: 1408.82
    east_m: -1419.58
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T73
  track:
    file: rec-00127.csv
  avoidance: false
  adsb_out: false
