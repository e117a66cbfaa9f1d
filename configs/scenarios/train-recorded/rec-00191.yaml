# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00191
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -479.28
    east_m: 834.29
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 299.876
  target:
    north_m: 996.26
    east_m: -1734.21
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00191.csv
  avoidance: false
  adsb_out: false
