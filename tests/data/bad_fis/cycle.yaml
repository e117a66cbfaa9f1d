# expect: cycle.yaml: systems: tree cycle: S1 -> S2 -> S1
format: fisra-fis/1
name: small
provenance: {kind: manual}
inputs:
  - {name: y}
outputs: [z]
systems:
  - name: S1
    inputs:
      - name: z
        universe: [0, 10]
        terms:
          - {name: lo, type: trapezoid, params: [0, 0, 2, 6]}
          - {name: hi, type: triangle, params: [2, 8, 10]}
    outputs:
      - name: m
        universe: [-1, 1]
        default: 0
        terms:
          - {name: neg, type: triangle, params: [-1, -1, 0]}
          - {name: pos, type: triangle, params: [0, 1, 1]}
    rules:
      - {if: {z: lo}, then: {m: neg}}
      - {if: {z: hi}, then: {m: pos}}
  - name: S2
    inputs:
      - name: m
        universe: [-1, 1]
        terms:
          - {name: neg, type: trapezoid, params: [-1, -1, -0.5, 0.5]}
          - {name: pos, type: trapezoid, params: [-0.5, 0.5, 1, 1]}
      - name: y
        universe: [0, 1]
        terms:
          - {name: small, type: gaussian, params: [0, 0.3]}
          - {name: big, type: bell, params: [0.3, 2, 1]}
    outputs:
      - name: z
        universe: [0, 100]
        default: 50
        terms:
          - {name: a, type: triangle, params: [0, 0, 50]}
          - {name: b, type: triangle, params: [0, 50, 100]}
          - {name: c, type: triangle, params: [50, 100, 100]}
    rules:
      - {if: {m: neg, y: small}, then: {z: a}}
      - {if: {m: pos, y: big}, then: {z: c}}
      - {if: {m: neg, y: big}, then: {z: b}, connective: or, weight: 0.5}
