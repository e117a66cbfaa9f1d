format: fisra-scenario/1
name: mix-ap-00021
description: 'generated: crossing, adsb vs avoids, conflict'
duration_s: 105.4
aircraft:
- id: uav1
  start:
    north_m: 379.59
    east_m: 1102.87
    alt_m: 154.18
    airspeed_mps: 23.735
    heading_deg: 251.007
  target:
    north_m: -391.26
    east_m: -1136.78
    alt_m: 154.18
  sensors:
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 799.53
    east_m: 851.25
    alt_m: 143.93
    airspeed_mps: 22.721
    heading_deg: 226.82
  target:
    north_m: -1166.05
    east_m: -1243.34
    alt_m: 143.93
  sensors:
  - radar
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
