# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00162
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 204.42
    east_m: 869.1
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 256.764
  target:
    north_m: -457.92
    east_m: -1946.87
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00162.csv
  avoidance: false
  adsb_out: false
