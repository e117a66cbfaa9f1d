# expect: no-aircraft.yaml: aircraft: expected at least one aircraft
format: fisra-scenario/1
name: x
duration_s: 5
aircraft: []
