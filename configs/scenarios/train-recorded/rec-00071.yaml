# manoeuvring firefighting AA460 (a4e704) from calfire.json.gz
format: fisra-scenario/1
name: rec-00071
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: 945.31
    east_m: -137.42
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 171.729
  target:
    north_m: -1979.2
    east_m: 287.72
    alt_m: 150.0
  sensors:
  - radar
  - adsb
- id: AA460
  track:
    file: rec-00071.csv
  avoidance: false
  adsb_out: false
