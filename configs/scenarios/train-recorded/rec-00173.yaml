# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00173
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -747.1
    east_m: -930.66
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 51.244
  target:
    north_m: 1252.01
    east_m: 1559.64
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00173.csv
  avoidance: false
  adsb_out: false
