# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00009
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 841.72
    east_m: -270.08
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 162.21
  target:
    north_m: -1904.37
    east_m: 611.04
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00009.csv
  avoidance: false
  adsb_out: false
