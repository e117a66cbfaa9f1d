# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: recorded-00004
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -952.34
    east_m: -70.7
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 4.246
  target:
    north_m: 1994.51
    east_m: 148.07
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: recorded-00004.csv
  avoidance: false
  adsb_out: true
