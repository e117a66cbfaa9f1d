# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00114
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -161.27
    east_m: -1278.8
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 82.812
  target:
    north_m: 250.23
    east_m: 1984.28
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00114.csv
  avoidance: false
  adsb_out: true
