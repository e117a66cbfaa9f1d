# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00000
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -508.33
    east_m: -680.83
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 53.253
  target:
    north_m: 1196.55
    east_m: 1602.58
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00000.csv
  avoidance: false
  adsb_out: false
