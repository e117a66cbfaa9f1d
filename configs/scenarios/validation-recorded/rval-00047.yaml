# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00047
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 821.28
    east_m: -902.34
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 132.307
  target:
    north_m: -1346.21
    east_m: 1479.09
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00047.csv
  avoidance: false
  adsb_out: true
