# manoeuvring firefighting T73 (a53d70) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00027
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1179.11
    east_m: 370.27
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 342.567
  target:
    north_m: 1908.13
    east_m: -599.2
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T73
  track:
    file: rec-ap-00027.csv
  avoidance: false
  adsb_out: true
