# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-00213
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 202.71
    east_m: 1064.64
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 259.22
  target:
    north_m: -374.08
    east_m: -1964.7
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: rec-00213.csv
  avoidance: false
  adsb_out: false
