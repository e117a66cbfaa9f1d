# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: rec-00115
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 910.66
    east_m: 548.8
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 211.075
  target:
    north_m: -1712.98
    east_m: -1032.32
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T71
  track:
    file: rec-00115.csv
  avoidance: false
  adsb_out: true
