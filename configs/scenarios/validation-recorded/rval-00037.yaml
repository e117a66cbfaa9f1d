# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00037
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -504.63
    east_m: -1076.73
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 64.889
  target:
    north_m: 848.74
    east_m: 1810.98
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00037.csv
  avoidance: false
  adsb_out: true
