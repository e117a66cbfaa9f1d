# manoeuvring gliders D-KWFW (3ed6a0) from alpi_italiane.json.gz
format: fisra-scenario/1
name: rec-ap-00022
description: 'recorded: gliders, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -696.52
    east_m: -498.94
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 35.615
  target:
    north_m: 1625.89
    east_m: 1164.67
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: D-KWFW
  track:
    file: rec-ap-00022.csv
  avoidance: false
  adsb_out: false
