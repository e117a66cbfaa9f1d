# A short head-on for timing-sensitive service tests: 2.4 km apart, 60 s.
format: fisra-scenario/1
name: short-head-on
duration_s: 60
aircraft:
  - id: uav1
    start: {north_m: 0, east_m: 0, alt_m: 200, airspeed_mps: 25, heading_deg: 0}
    target: {north_m: 4800, east_m: 0, alt_m: 200}
    sensors: [radar, adsb]
  - id: uav2
    start: {north_m: 2400, east_m: 0, alt_m: 200, airspeed_mps: 25, heading_deg: 180}
    target: {north_m: -2400, east_m: 0, alt_m: 200}
    sensors: [radar, adsb]
