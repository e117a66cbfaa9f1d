# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00024
description: 'recorded: readsb, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 292.36
    east_m: -996.49
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 106.351
  target:
    north_m: -563.05
    east_m: 1919.11
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00024.csv
  avoidance: false
  adsb_out: true
