# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00008
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -439.12
    east_m: -820.32
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 61.84
  target:
    north_m: 943.88
    east_m: 1763.26
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00008.csv
  avoidance: false
  adsb_out: true
