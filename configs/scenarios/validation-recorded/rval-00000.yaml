# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00000
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 711.9
    east_m: 517.91
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 216.036
  target:
    north_m: -1617.29
    east_m: -1176.59
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00000.csv
  avoidance: false
  adsb_out: false
