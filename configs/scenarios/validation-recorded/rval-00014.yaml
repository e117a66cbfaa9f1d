# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00014
description: 'recorded: readsb, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 742.72
    east_m: 641.05
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 220.798
  target:
    north_m: -1514.04
    east_m: -1306.79
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00014.csv
  avoidance: false
  adsb_out: true
