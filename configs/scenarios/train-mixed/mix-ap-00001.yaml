format: fisra-scenario/1
name: mix-ap-00001
description: 'generated: crossing, radar+adsb vs avoids, conflict'
duration_s: 88.8
aircraft:
- id: uav1
  start:
    north_m: 906.91
    east_m: -452.12
    alt_m: 259.41
    airspeed_mps: 27.117
    heading_deg: 153.502
  target:
    north_m: -1203.19
    east_m: 599.82
    alt_m: 259.41
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -1114.14
    east_m: 83.67
    alt_m: 235.89
    airspeed_mps: 29.074
    heading_deg: 356.662
  target:
    north_m: 1756.29
    east_m: -83.75
    alt_m: 235.89
  sensors:
  - radar
  adsb_out: false
  aircraft_profile: arduplane
