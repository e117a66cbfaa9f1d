# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00190
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -766.42
    east_m: -690.25
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 42.007
  target:
    north_m: 1486.13
    east_m: 1338.43
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00190.csv
  avoidance: false
  adsb_out: false
