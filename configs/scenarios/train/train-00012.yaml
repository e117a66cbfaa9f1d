format: fisra-scenario/1
name: train-00012
description: 'generated: overtaking, radar+adsb vs avoids+adsb-out, conflict'
duration_s: 87.3
aircraft:
- id: uav1
  start:
    north_m: 519.38
    east_m: 568.48
    alt_m: 274.11
    airspeed_mps: 19.357
    heading_deg: 227.584
  target:
    north_m: -956.95
    east_m: -1047.42
    alt_m: 274.11
  sensors:
  - radar
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 833.34
    east_m: 725.2
    alt_m: 266.0
    airspeed_mps: 33.627
    heading_deg: 225.378
  target:
    north_m: -724.41
    east_m: -853.23
    alt_m: 266.0
  sensors:
  - radar
  - adsb
