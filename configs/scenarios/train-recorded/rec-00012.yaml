# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00012
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -779.55
    east_m: -351.62
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 24.278
  target:
    north_m: 1823.12
    east_m: 822.33
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00012.csv
  avoidance: false
  adsb_out: false
