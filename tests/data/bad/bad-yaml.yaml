# expect: bad-yaml.yaml: line 4: expected
format: fisra-scenario/1
name: [unclosed
duration_s: 5
