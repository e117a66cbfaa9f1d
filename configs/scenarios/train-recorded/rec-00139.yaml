# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-00139
description: 'recorded: gliders, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 979.6
    east_m: 152.9
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 188.871
  target:
    north_m: -1976.07
    east_m: -308.43
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: D-KWFW
  track:
    file: rec-00139.csv
  avoidance: false
  adsb_out: true
