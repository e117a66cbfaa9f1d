# manoeuvring firefighting T73 (a53d70) from calfire.json.gz
format: fisra-scenario/1
name: rec-00202
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -903.53
    east_m: 638.36
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 324.758
  target:
    north_m: 1633.45
    east_m: -1154.05
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T73
  track:
    file: rec-00202.csv
  avoidance: false
  adsb_out: true
