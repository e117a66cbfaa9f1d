format: fisra-scenario/1
name: mix-ap-00026
description: 'generated: crossing, radar+adsb vs adsb-out, conflict'
duration_s: 102.4
aircraft:
- id: uav1
  start:
    north_m: -961.85
    east_m: 752.44
    alt_m: 203.81
    airspeed_mps: 24.721
    heading_deg: 321.964
  target:
    north_m: 1527.73
    east_m: -1195.12
    alt_m: 203.81
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -33.09
    east_m: 984.85
    alt_m: 217.47
    airspeed_mps: 21.827
    heading_deg: 274.172
  target:
    north_m: 149.95
    east_m: -1524.3
    alt_m: 217.47
  sensors:
  - radar
  - adsb
  avoidance: false
