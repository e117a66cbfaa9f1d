format: fisra-scenario/1
name: mix-ap-00032
description: 'generated: overtaking, adsb vs avoids+adsb-out, conflict'
duration_s: 91.5
aircraft:
- id: uav1
  start:
    north_m: -271.47
    east_m: -800.91
    alt_m: 172.24
    airspeed_mps: 19.833
    heading_deg: 71.276
  target:
    north_m: 447.42
    east_m: 1320.01
    alt_m: 172.24
  sensors:
  - adsb
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: -445.59
    east_m: -1242.54
    alt_m: 147.78
    airspeed_mps: 32.41
    heading_deg: 74.517
  target:
    north_m: 394.81
    east_m: 1791.4
    alt_m: 147.78
  sensors:
  - adsb
  aircraft_profile: arduplane
