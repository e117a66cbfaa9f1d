# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00031
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 853.33
    east_m: 600.29
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 215.125
  target:
    north_m: -1635.8
    east_m: -1150.73
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00031.csv
  avoidance: false
  adsb_out: true
