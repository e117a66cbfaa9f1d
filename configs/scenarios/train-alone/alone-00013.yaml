# manoeuvring firefighting T71 (a52add) from calfire.json.gz
format: fisra-scenario/1
name: alone-00013
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1249.92
    east_m: -7.07
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 179.676
  target:
    north_m: -1999.97
    east_m: 11.31
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T71
  track:
    file: alone-00013.csv
  avoidance: false
  adsb_out: true
