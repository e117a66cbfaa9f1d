# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00130
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -604.68
    east_m: 696.9
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 310.947
  target:
    north_m: 1310.72
    east_m: -1510.63
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00130.csv
  avoidance: false
  adsb_out: true
