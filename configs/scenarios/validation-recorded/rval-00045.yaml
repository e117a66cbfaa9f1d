# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00045
description: 'recorded: readsb, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1064.68
    east_m: 606.6
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 330.328
  target:
    north_m: 1737.75
    east_m: -990.07
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00045.csv
  avoidance: false
  adsb_out: true
