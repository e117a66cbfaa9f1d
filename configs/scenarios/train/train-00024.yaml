format: fisra-scenario/1
name: train-00024
description: 'generated: crossing, cooperative, conflict'
duration_s: 89.3
aircraft:
- id: uav1
  start:
    north_m: 273.54
    east_m: 1065.25
    alt_m: 218.2
    airspeed_mps: 28.416
    heading_deg: 255.599
  target:
    north_m: -418.2
    east_m: -1628.6
    alt_m: 218.2
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -751.36
    east_m: -229.86
    alt_m: 197.79
    airspeed_mps: 18.594
    heading_deg: 17.298
  target:
    north_m: 1371.34
    east_m: 431.21
    alt_m: 197.79
  sensors:
  - radar
  - adsb
