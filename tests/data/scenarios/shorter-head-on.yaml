# The shortest head-on that still alerts, for the test flown at 1x: 1.5 km apart, 36 s.
format: fisra-scenario/1
name: shorter-head-on
duration_s: 36
aircraft:
  - id: uav1
    start: {north_m: 0, east_m: 0, alt_m: 200, airspeed_mps: 25, heading_deg: 0}
    target: {north_m: 3000, east_m: 0, alt_m: 200}
    sensors: [radar, adsb]
  - id: uav2
    start: {north_m: 1500, east_m: 0, alt_m: 200, airspeed_mps: 25, heading_deg: 180}
    target: {north_m: -1500, east_m: 0, alt_m: 200}
    sensors: [radar, adsb]
