# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00023
description: 'recorded: readsb, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1074.39
    east_m: 272.06
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 345.79
  target:
    north_m: 1938.81
    east_m: -490.94
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00023.csv
  avoidance: false
  adsb_out: true
