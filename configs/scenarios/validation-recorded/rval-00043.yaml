# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00043
description: 'recorded: readsb, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1114.14
    east_m: 617.86
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 330.989
  target:
    north_m: 1749.05
    east_m: -969.96
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00043.csv
  avoidance: false
  adsb_out: false
