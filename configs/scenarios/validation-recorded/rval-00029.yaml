# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00029
description: 'recorded: readsb, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -279.9
    east_m: 880.07
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 287.643
  target:
    north_m: 606.16
    east_m: -1905.93
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00029.csv
  avoidance: false
  adsb_out: true
