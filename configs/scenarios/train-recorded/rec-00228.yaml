# manoeuvring firefighting N425DF (a50e83) from calfire.json.gz
format: fisra-scenario/1
name: rec-00228
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1136.78
    east_m: -6.04
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 0.304
  target:
    north_m: 1999.97
    east_m: 10.63
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N425DF
  track:
    file: rec-00228.csv
  avoidance: false
  adsb_out: false
