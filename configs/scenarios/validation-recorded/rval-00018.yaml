# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00018
description: 'recorded: readsb, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1017.38
    east_m: 164.53
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 350.813
  target:
    north_m: 1974.35
    east_m: -319.3
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00018.csv
  avoidance: false
  adsb_out: false
