# manoeuvring firefighting T72 (a53602) from calfire.json.gz
format: fisra-scenario/1
name: alone-00014
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 104.1
    east_m: -1181.04
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 95.037
  target:
    north_m: -175.61
    east_m: 1992.28
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: T72
  track:
    file: alone-00014.csv
  avoidance: false
  adsb_out: true
