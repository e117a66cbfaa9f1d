# expect: wind-not-mapping.yaml: wind: expected a mapping, got number 5
format: fisra-scenario/1
name: bad
duration_s: 10
aircraft:
  - id: a
    start: {north_m: 0, east_m: 0, alt_m: 100, airspeed_mps: 25, heading_deg: 0}
    target: {north_m: 1000, east_m: 0, alt_m: 100}
wind: 5
