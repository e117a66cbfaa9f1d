# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00112
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1018.98
    east_m: -311.22
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 163.016
  target:
    north_m: -1912.77
    east_m: 584.21
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00112.csv
  avoidance: false
  adsb_out: true
