# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00043
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1008.8
    east_m: -201.9
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 11.318
  target:
    north_m: 1961.11
    east_m: 392.49
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N429DF
  track:
    file: rec-ap-00043.csv
  avoidance: false
  adsb_out: false
