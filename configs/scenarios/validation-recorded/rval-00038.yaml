# manoeuvring gliders F-CHDN (ddfd15) from luberon.json.gz
format: fisra-scenario/1
name: rval-00038
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -931.71
    east_m: -128.42
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 7.848
  target:
    north_m: 1981.27
    east_m: 273.09
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: F-CHDN
  track:
    file: rval-00038.csv
  avoidance: false
  adsb_out: false
