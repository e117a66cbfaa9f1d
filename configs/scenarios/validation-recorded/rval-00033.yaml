# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00033
description: 'recorded: readsb, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 614.22
    east_m: 598.27
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 224.246
  target:
    north_m: -1432.7
    east_m: -1395.49
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00033.csv
  avoidance: false
  adsb_out: true
