# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-00217
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 756.29
    east_m: -728.34
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 136.079
  target:
    north_m: -1440.59
    east_m: 1387.34
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T71
  track:
    file: rec-00217.csv
  avoidance: false
  adsb_out: false
