# manoeuvring firefighting T73 (a53d70) from calfire.json.gz
format: fisra-scenario/1
name: rec-00027
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -435.03
    east_m: 1012.21
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 293.257
  target:
    north_m: 789.72
    east_m: -1837.48
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T73
  track:
    file: rec-00027.csv
  avoidance: false
  adsb_out: true
