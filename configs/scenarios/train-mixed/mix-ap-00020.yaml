format: fisra-scenario/1
name: mix-ap-00020
description: 'generated: head-on, adsb vs avoids+adsb-out, conflict'
duration_s: 101.0
aircraft:
- id: uav1
  start:
    north_m: -1139.74
    east_m: 140.18
    alt_m: 188.11
    airspeed_mps: 25.588
    heading_deg: 352.988
  target:
    north_m: 1155.8
    east_m: -142.15
    alt_m: 188.11
  sensors:
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 1345.05
    east_m: -204.56
    alt_m: 169.61
    airspeed_mps: 29.445
    heading_deg: 176.219
  target:
    north_m: -1705.42
    east_m: -2.98
    alt_m: 169.61
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
