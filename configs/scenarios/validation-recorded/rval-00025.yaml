# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00025
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -918.55
    east_m: 553.06
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 328.948
  target:
    north_m: 1713.4
    east_m: -1031.64
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00025.csv
  avoidance: false
  adsb_out: false
