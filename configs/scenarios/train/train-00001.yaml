format: fisra-scenario/1
name: train-00001
description: 'generated: crossing, cooperative, conflict'
duration_s: 95.1
aircraft:
- id: uav1
  start:
    north_m: -239.61
    east_m: 1238.77
    alt_m: 152.55
    airspeed_mps: 29.769
    heading_deg: 280.947
  target:
    north_m: 327.54
    east_m: -1693.4
    alt_m: 152.55
  sensors:
  - radar
  - adsb
- id: uav2
  start:
    north_m: -1242.13
    east_m: -172.36
    alt_m: 165.07
    airspeed_mps: 29.54
    heading_deg: 8.874
  target:
    north_m: 1496.6
    east_m: 255.23
    alt_m: 165.07
  sensors:
  - radar
  - adsb
