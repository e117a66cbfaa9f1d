# manoeuvring firefighting T73 (a53d70) from calfire.json.gz
format: fisra-scenario/1
name: rec-ap-00075
description: 'recorded: firefighting, radar+adsb vs adsb-out, conflict'
duration_s: 120.0
aircraft:
- id: uav
  start:
    north_m: -1036.53
    east_m: -310.15
    alt_m: 150.0
    airspeed_mps: 22.0
    heading_deg: 16.658
  target:
    north_m: 1916.07
    east_m: 573.32
    alt_m: 150.0
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: T73
  track:
    file: rec-ap-00075.csv
  avoidance: false
  adsb_out: true
