# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00017
description: 'recorded: readsb, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 852.95
    east_m: -745.9
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 138.83
  target:
    north_m: -1505.53
    east_m: 1316.58
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00017.csv
  avoidance: false
  adsb_out: true
