# manoeuvring firefighting T73 (a53d70) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00086
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -783.79
    east_m: -1050.44
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 53.271
  target:
    north_m: 1196.05
    east_m: 1602.95
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T73
  track:
    file: rec-ap-00086.csv
  avoidance: false
  adsb_out: true
