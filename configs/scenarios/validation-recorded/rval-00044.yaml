# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00044
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 1116.9
    east_m: 383.83
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 198.966
  target:
    north_m: -1891.43
    east_m: -650.0
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00044.csv
  avoidance: false
  adsb_out: true
