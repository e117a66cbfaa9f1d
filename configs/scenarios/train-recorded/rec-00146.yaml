# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00146
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -989.73
    east_m: 244.21
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 346.14
  target:
    north_m: 1941.76
    east_m: -479.12
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00146.csv
  avoidance: false
  adsb_out: false
