format: fisra-scenario/1
name: mix-00073
description: 'generated: vertical, radar+adsb vs avoids, conflict'
duration_s: 89.7
aircraft:
- id: uav1
  start:
    north_m: -796.26
    east_m: 226.16
    alt_m: 198.03
    airspeed_mps: 20.23
    heading_deg: 344.144
  target:
    north_m: 1338.05
    east_m: -380.05
    alt_m: 198.03
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 397.41
    east_m: -729.04
    alt_m: 330.67
    airspeed_mps: 19.964
    heading_deg: 118.664
  target:
    north_m: -788.23
    east_m: 1439.82
    alt_m: 88.22
  climb_max_mps: 2.745
  sensors:
  - radar
  adsb_out: false
