# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00028
description: 'recorded: readsb, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -830.56
    east_m: 673.73
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 320.952
  target:
    north_m: 1553.24
    east_m: -1259.94
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00028.csv
  avoidance: false
  adsb_out: true
