# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00194
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -870.9
    east_m: 369.5
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 337.01
  target:
    north_m: 1841.14
    east_m: -781.15
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00194.csv
  avoidance: false
  adsb_out: true
