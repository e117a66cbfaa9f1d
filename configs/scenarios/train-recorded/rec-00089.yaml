# manoeuvring firefighting T73 (a53d70) from calfire.json.gz
format: fisra-scenario/1
name: rec-00089
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 376.28
    east_m: 881.36
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 246.881
  target:
    north_m: -785.29
    east_m: -1839.38
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T73
  track:
    file: rec-00089.csv
  avoidance: false
  adsb_out: true
