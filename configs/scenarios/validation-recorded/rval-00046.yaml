# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00046
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -626.89
    east_m: 857.39
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 306.173
  target:
    north_m: 1180.45
    east_m: -1614.48
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00046.csv
  avoidance: false
  adsb_out: true
