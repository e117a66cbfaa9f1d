# manoeuvring firefighting AA460 (a4e704) from calfire.json.gz
format: fisra-scenario/1
name: alone-00001
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -672.37
    east_m: 1005.73
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 303.764
  target:
    north_m: 1111.56
    east_m: -1662.66
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: AA460
  track:
    file: alone-00001.csv
  avoidance: false
  adsb_out: true
