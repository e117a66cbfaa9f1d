# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00003
description: 'recorded: readsb, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -878.69
    east_m: 453.18
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 332.718
  target:
    north_m: 1777.52
    east_m: -916.74
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00003.csv
  avoidance: false
  adsb_out: false
