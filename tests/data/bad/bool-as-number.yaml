# expect: bool-as-number.yaml: aircraft[0].start.heading_deg: expected a finite number, got boolean True
format: fisra-scenario/1
name: bad
duration_s: 10
aircraft:
  - id: a
    start: {north_m: 0, east_m: 0, alt_m: 100, airspeed_mps: 25, heading_deg: true}
    target: {north_m: 1000, east_m: 0, alt_m: 100}
