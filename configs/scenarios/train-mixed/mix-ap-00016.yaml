format: fisra-scenario/1
name: mix-ap-00016
description: 'generated: crossing, radar vs avoids+adsb-out, conflict'
duration_s: 91.1
aircraft:
- id: uav1
  start:
    north_m: -808.39
    east_m: -76.71
    alt_m: 178.88
    airspeed_mps: 18.179
    heading_deg: 5.421
  target:
    north_m: 1958.9
    east_m: 185.89
    alt_m: 178.88
  sensors:
  - radar
  adsb_out: false
  aircraft_profile: arduplane
- id: uav2
  start:
    north_m: 235.36
    east_m: -1065.33
    alt_m: 180.11
    airspeed_mps: 28.586
    heading_deg: 105.092
  target:
    north_m: -298.67
    east_m: 914.96
    alt_m: 180.11
  sensors:
  - adsb
  aircraft_profile: arduplane
