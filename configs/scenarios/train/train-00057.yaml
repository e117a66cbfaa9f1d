format: fisra-scenario/1
name: train-00057
description: 'generated: overtaking, adsb vs avoids, conflict'
duration_s: 95.7
aircraft:
- id: uav1
  start:
    north_m: 210.29
    east_m: 929.71
    alt_m: 144.27
    airspeed_mps: 20.942
    heading_deg: 257.255
  target:
    north_m: -372.27
    east_m: -1645.81
    alt_m: 144.27
  sensors:
  - adsb
  adsb_out: false
- id: uav2
  start:
    north_m: 530.27
    east_m: 1340.11
    alt_m: 137.13
    airspeed_mps: 34.0
    heading_deg: 248.851
  target:
    north_m: -679.84
    east_m: -1787.96
    alt_m: 137.13
  sensors:
  - adsb
  adsb_out: false
