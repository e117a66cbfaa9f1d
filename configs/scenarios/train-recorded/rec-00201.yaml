# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00201
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 318.78
    east_m: -1100.04
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 106.161
  target:
    north_m: -556.68
    east_m: 1920.96
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00201.csv
  avoidance: false
  adsb_out: true
