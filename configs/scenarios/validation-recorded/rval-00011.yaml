# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00011
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 244.79
    east_m: -820.41
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 106.614
  target:
    north_m: -571.85
    east_m: 1916.51
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00011.csv
  avoidance: false
  adsb_out: false
