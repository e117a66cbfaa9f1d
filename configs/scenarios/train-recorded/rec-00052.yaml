# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00052
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -314.85
    east_m: 785.24
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 291.849
  target:
    north_m: 744.31
    east_m: -1856.34
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00052.csv
  avoidance: false
  adsb_out: true
