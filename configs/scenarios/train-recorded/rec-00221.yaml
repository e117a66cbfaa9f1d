# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00221
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 852.44
    east_m: 316.64
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 200.378
  target:
    north_m: -1874.84
    east_m: -696.41
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00221.csv
  avoidance: false
  adsb_out: true
