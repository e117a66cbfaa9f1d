# manoeuvring readsb N899DN (ac671b) from trace_full_ac671b.json
format: fisra-scenario/1
name: rval-00042
description: 'recorded: readsb, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -349.41
    east_m: 823.49
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 292.992
  target:
    north_m: 781.2
    east_m: -1841.12
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: N899DN
  track:
    file: rval-00042.csv
  avoidance: false
  adsb_out: true
