# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-00135
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 84.93
    east_m: -1033.66
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 94.697
  target:
    north_m: -163.77
    east_m: 1993.28
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T71
  track:
    file: rec-00135.csv
  avoidance: false
  adsb_out: false
