# expect: slow-start.yaml: aircraft[0].start.airspeed_mps: expected a speed within [v_min_mps, v_max_mps] = [15.0, 35.0], got 5.0
format: fisra-scenario/1
name: bad
duration_s: 10
aircraft:
  - id: a
    start: {north_m: 0, east_m: 0, alt_m: 100, airspeed_mps: 5, heading_deg: 0}
    target: {north_m: 1000, east_m: 0, alt_m: 100}
