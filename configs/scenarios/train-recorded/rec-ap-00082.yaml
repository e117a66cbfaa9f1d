# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-ap-00082
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 859.54
    east_m: -819.26
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 136.374
  target:
    north_m: -1447.73
    east_m: 1379.89
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: D-KWFW
  track:
    file: rec-ap-00082.csv
  avoidance: false
  adsb_out: true
