# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00198
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 313.32
    east_m: -1236.1
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 104.224
  target:
    north_m: -491.41
    east_m: 1938.69
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00198.csv
  avoidance: false
  adsb_out: false
