# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00005
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1155.3
    east_m: -472.72
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 157.747
  target:
    north_m: -1851.04
    east_m: 757.39
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00005.csv
  avoidance: false
  adsb_out: false
