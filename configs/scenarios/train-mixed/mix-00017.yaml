format: fisra-scenario/1
name: mix-00017
description: 'generated: overtaking, radar vs avoids, conflict'
duration_s: 100.8
aircraft:
- id: uav1
  start:
    north_m: 935.67
    east_m: -366.07
    alt_m: 132.54
    airspeed_mps: 20.603
    heading_deg: 158.633
  target:
    north_m: -1159.82
    east_m: 453.76
    alt_m: 132.54
  sensors:
  - radar
- id: uav2
  start:
    north_m: 1200.55
    east_m: -702.62
    alt_m: 122.54
    airspeed_mps: 30.956
    heading_deg: 150.141
  target:
    north_m: -1441.98
    east_m: 814.41
    alt_m: 122.54
  sensors:
  - radar
  adsb_out: false
