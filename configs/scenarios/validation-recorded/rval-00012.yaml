# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00012
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -947.25
    east_m: -787.33
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 39.732
  target:
    north_m: 1538.08
    east_m: 1278.4
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00012.csv
  avoidance: false
  adsb_out: true
