# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00026
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1199.13
    east_m: 285.35
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 346.615
  target:
    north_m: 1945.67
    east_m: -463.0
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00026.csv
  avoidance: false
  adsb_out: true
