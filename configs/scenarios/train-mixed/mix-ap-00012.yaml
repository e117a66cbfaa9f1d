format: fisra-scenario/1
name: mix-ap-00012
description: 'generated: overtaking, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 107.9
aircraft:
- id: uav1
  start:
    north_m: -237.33
    east_m: -1057.27
    alt_m: 245.77
    airspeed_mps: 18.827
    heading_deg: 77.348
  target:
    north_m: 408.39
    east_m: 1819.26
    alt_m: 245.77
  sensors:
  - radar
  - adsb
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -452.35
    east_m: -1418.92
    alt_m: 263.91
    airspeed_mps: 33.67
    heading_deg: 72.375
  target:
    north_m: 335.42
    east_m: 1060.69
    alt_m: 263.91
  sensors:
  - radar
  aircraft_profile: arduplane
