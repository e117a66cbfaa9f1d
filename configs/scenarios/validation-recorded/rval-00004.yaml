# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00004
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 537.37
    east_m: 1138.47
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 244.732
  target:
    north_m: -853.7
    east_m: -1808.64
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00004.csv
  avoidance: false
  adsb_out: true
