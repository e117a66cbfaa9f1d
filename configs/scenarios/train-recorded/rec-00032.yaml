# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00032
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 33.19
    east_m: -973.7
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 91.952
  target:
    north_m: -68.13
    east_m: 1998.84
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00032.csv
  avoidance: false
  adsb_out: false
