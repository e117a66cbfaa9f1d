# manoeuvring firefighting T72 (a53602) from calfire.json.gz
format: fisra-scenario/1
name: alone-00002
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 925.4
    east_m: 203.16
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 192.382
  target:
    north_m: -1953.48
    east_m: -428.85
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T72
  track:
    file: alone-00002.csv
  avoidance: false
  adsb_out: true
