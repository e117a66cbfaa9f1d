# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00022
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 782.96
    east_m: 797.62
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 225.531
  target:
    north_m: -1401.04
    east_m: -1427.27
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00022.csv
  avoidance: false
  adsb_out: true
