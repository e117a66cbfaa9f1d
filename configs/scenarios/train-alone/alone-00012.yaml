# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: alone-00012
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -857.99
    east_m: 371.06
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 336.613
  target:
    north_m: 1835.69
    east_m: -793.89
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N429DF
  track:
    file: alone-00012.csv
  avoidance: false
  adsb_out: true
