# manoeuvring firefighting N429DF (a51d5f) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00062
description: 'recorded: firefighting, radar+adsb vs dark, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -484.95
    east_m: 921.94
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 297.745
  target:
    north_m: 931.07
    east_m: -1770.06
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: N429DF
  track:
    file: rec-ap-00062.csv
  avoidance: false
  adsb_out: false
