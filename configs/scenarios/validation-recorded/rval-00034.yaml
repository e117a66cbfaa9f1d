# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00034
description: 'recorded: readsb, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 774.79
    east_m: -1021.3
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 127.185
  target:
    north_m: -1208.79
    east_m: 1593.37
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00034.csv
  avoidance: false
  adsb_out: false
