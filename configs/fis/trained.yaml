format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: manual.yaml
  seed: 1
  generations: 30
  selected_generation: 30
  ga:
    library: deap 1.4
    population: 24
    generations: 30
    cxpb: 0.6
    mutpb: 0.5
    indpb: 0.08
    sigma_frac: 0.06
    tournament: 3
    elite: 2
    fitness: normalised
    validate_every: 5
    seed_output: w_h
  fitness: {name: normalised, start: 1.502096, best: 0.953965}
  training_scenarios: {count: 40, sha256: 566b8a80c2d1009058a94d5798e81f2e37131ae6064be9867777ee7a5fd683b2}
  validation:
    generation: 30
    encounters: 100
    nmac: 5
    nmac_without: 100
    risk_ratio: 0.05
    induced_nmac: 0
    collisions: 7
    median_extra_path_pct: 10.04614738922093
    fitness: 1.7336245132350674
  command: fisra train --scenarios configs/scenarios/train --validation configs/scenarios/validation --seed 1 --generations
    30 --population 24 --workers 2 --out configs/fis/trained.yaml
inputs_outside_universe: clamp
inputs:
- {name: bearing_deg, unit: deg, description: 'psi_oi: bearing of the intruder from the ownship nose, (-180, 180], right positive'}
- {name: rel_heading_deg, unit: deg, description: 'psi_i/o = psi_i - psi_o, wrapped to (-180, 180]'}
- {name: desired_turn_deg, unit: deg, description: 'psi^d - psi: the turn the target follower wants, (-180, 180]'}
- {name: d_h_m, unit: m, description: 'd_h: horizontal distance to the intruder (eq. 24)'}
- {name: v_x_mps, unit: m/s, description: 'V_x: horizontal closure rate, positive closing (eq. 27)'}
- {name: dh_target_m, unit: m, description: 'Delta h_T: target height above the ownship (eq. 17)'}
- {name: d_v_m, unit: m, description: 'd_v = p_di - p_do: intruder below positive (eq. 25)'}
- {name: abs_d_v_m, unit: m, description: '|d_v|: vertical separation'}
- {name: v_z_mps, unit: m/s, description: 'V_z: vertical closure rate, positive closing'}
outputs: [dpsi_ca_deg, dvx_ca_mps, dh_ca_m, dvz_ca_mps, w_h]
systems:
- name: A1
  description: turn away from the intruder's side; head-on (rel. heading 180) breaks left
  inputs:
  - name: bearing_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Left
      type: trapezoid
      params: [-195.5732329508878, -151.09992659982902, -60, -7.201260909101379]
    - name: Ahead
      type: triangle
      params: [-6.840083372945156, 0, 70.33289399881825]
    - name: Right
      type: trapezoid
      params: [-6.4692389021568735, 86.46873206555475, 154.09150587484493, 169.17187122409464]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -180, -90, 14.582121068071913]
    - name: Zero
      type: triangle
      params: [-90, 0, 90]
    - name: Positive
      type: trapezoid
      params: [0, 90, 158.99739800130044, 180]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -1, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.5172656314738102, 0.08977188444290934, 0.5811553262732345]
    - name: Right
      type: trapezoid
      params: [0, 0.5, 0.9764163609549749, 1.1441932746021457]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {bearing_deg: Left, rel_heading_deg: Negative}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Left, rel_heading_deg: Zero}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Left, rel_heading_deg: Positive}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Ahead, rel_heading_deg: Negative}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Ahead, rel_heading_deg: Zero}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Ahead, rel_heading_deg: Positive}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Right, rel_heading_deg: Negative}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Right, rel_heading_deg: Zero}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Right, rel_heading_deg: Positive}
    then: {a_geom_sense: Left}
- name: A2
  description: 'the paper''s Table 1: horizontal threat from relative heading and distance'
  inputs:
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-192.05117882710363, -180, -90, 14.17965879011896]
    - name: Zero
      type: triangle
      params: [-90, -20.457718732119982, 90]
    - name: Positive
      type: trapezoid
      params: [-24.901292400205964, 90, 180, 180]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-186.4003681094336, 0, 300, 608.2747327535659]
    - name: Medium
      type: triangle
      params: [300, 600, 900]
    - name: High
      type: trapezoid
      params: [600, 900, 1200, 1200]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.06747647412737535, 0, 0.25, 0.5600914467257702]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.4834715169511095, 0.75, 1, 1.0900724437782041]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {rel_heading_deg: Negative, d_h_m: Low}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Negative, d_h_m: Medium}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Negative, d_h_m: High}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: Low}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: Medium}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: High}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Positive, d_h_m: Low}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Positive, d_h_m: Medium}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Positive, d_h_m: High}
    then: {a_threat: Low}
- name: A5
  description: geometry decides the sense; with none, turn the way the target lies
  inputs:
  - name: a_geom_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -0.9673767831024824, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Right
      type: trapezoid
      params: [-0.17551132283553705, 0.6016803414168569, 0.9710617350920141, 1.039292716122252]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -180, -60.213763587153416, 0]
    - name: Zero
      type: triangle
      params: [-83.8866543028043, 17.62302859171265, 104.50276183857243]
    - name: Positive
      type: trapezoid
      params: [-18.08985968406562, 90, 151.82150579546462, 155.03108277904454]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.0579283306509384, -1, -0.3675707185879076, 0.07818349620280633]
    - name: Zero
      type: triangle
      params: [-0.3932685980445567, 0, 0.47960185548429307]
    - name: Right
      type: trapezoid
      params: [0, 0.8775100490468128, 0.9488003815069307, 1.1508551868154522]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_geom_sense: Left, desired_turn_deg: Negative}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Zero}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Positive}
    then: {a_sense: Left}
  - if: {a_geom_sense: Zero, desired_turn_deg: Negative}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Zero, desired_turn_deg: Zero}
    then: {a_sense: Right}
  - if: {a_geom_sense: Zero, desired_turn_deg: Positive}
    then: {a_sense: Right}
  - if: {a_geom_sense: Right, desired_turn_deg: Negative}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Right, desired_turn_deg: Zero}
    then: {a_sense: Right}
  - if: {a_geom_sense: Right, desired_turn_deg: Positive}
    then: {a_sense: Right}
- name: A3
  description: 'heading change: the sense, larger when close'
  inputs:
  - name: a_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -1, -0.5, 0.037498366894719595]
    - name: Zero
      type: triangle
      params: [-0.7690283090097414, 0, 0.31653770381231483]
    - name: Right
      type: trapezoid
      params: [0.13020906600546606, 0.5696014289967029, 0.9995657886717861, 1]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-74.74323023645964, 0, 300, 600]
    - name: Medium
      type: triangle
      params: [238.00801987478798, 600, 737.5741058479346]
    - name: High
      type: trapezoid
      params: [647.5653511060445, 950.7594753712824, 1200, 1211.0413288983218]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-90, -90, -45, 8.084028993544559]
    - name: Zero
      type: triangle
      params: [-42.11309144318287, -9.16122903776806, 45]
    - name: Right
      type: trapezoid
      params: [-8.540711823444248, 62.56581417931528, 90, 103.17556346336326]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_sense: Left, d_h_m: Low}
    then: {dpsi_ca_deg: Left}
  - if: {a_sense: Left, d_h_m: Medium}
    then: {dpsi_ca_deg: Left}
  - if: {a_sense: Left, d_h_m: High}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Zero, d_h_m: Low}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Zero, d_h_m: Medium}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Zero, d_h_m: High}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Right, d_h_m: Low}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: Medium}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: High}
    then: {dpsi_ca_deg: Right}
- name: A4
  description: slow the closure when the threat is high and closing
  inputs:
  - name: a_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.09812532248455452, 0, 0.2725902584038836, 0.38364537458431924]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 0.9209965881376972, 1]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-60, -39.45309730016635, -20, 8.29707475780525]
    - name: Zero
      type: triangle
      params: [-31.259847855074376, 0, 20]
    - name: Positive
      type: trapezoid
      params: [0, 28.71888113273375, 60, 69.12690999384128]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-10.132048445949863, -10.07780457067805, -5, 0]
    - name: Zero
      type: triangle
      params: [-5, -0.5977567544345592, 5.259240797328839]
    - name: Increase
      type: trapezoid
      params: [0, 5, 9.771613711539484, 10.061715814548863]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_threat: Low, v_x_mps: Negative}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Low, v_x_mps: Zero}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: Low, v_x_mps: Positive}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Negative}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: Medium, v_x_mps: Zero}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Positive}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: High, v_x_mps: Negative}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: High, v_x_mps: Zero}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: High, v_x_mps: Positive}
    then: {dvx_ca_mps: Decrease}
- name: B1
  description: move away vertically; co-altitude follows the target's side
  inputs:
  - name: d_v_m
    universe: [-300, 300]
    unit: m
    terms:
    - name: Above
      type: trapezoid
      params: [-319.62982039360077, -294.27938636447044, -60, 5.127938706728826]
    - name: Level
      type: triangle
      params: [-60, 0, 60]
    - name: Below
      type: trapezoid
      params: [-27.420610142516995, 62.14439809889372, 300, 300]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-219.63271358448577, -200, -50.34332183417431, 0]
    - name: Zero
      type: triangle
      params: [-34.417180469431834, 0, 55.11960513235813]
    - name: Positive
      type: trapezoid
      params: [-43.24181627589024, 37.05229879558442, 200, 200]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1, -1, -0.5, 0.06921265910765068]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.40775920998184445]
    - name: Climb
      type: trapezoid
      params: [0, 0.5, 1, 1.2460155158745772]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_v_m: Above, dh_target_m: Negative}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Zero}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Positive}
    then: {b_sense: Descend}
  - if: {d_v_m: Level, dh_target_m: Negative}
    then: {b_sense: Descend}
  - if: {d_v_m: Level, dh_target_m: Zero}
    then: {b_sense: Zero}
  - if: {d_v_m: Level, dh_target_m: Positive}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Negative}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Zero}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Positive}
    then: {b_sense: Climb}
- name: B2
  description: vertical threat from separation and vertical closure
  inputs:
  - name: abs_d_v_m
    universe: [0, 300]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 15.856969576202712, 72.84594498842452, 150]
    - name: Medium
      type: triangle
      params: [75, 150, 225]
    - name: High
      type: trapezoid
      params: [150, 224.9746512202937, 298.7178741807376, 300]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10, -10, -0.6280030913788308, 0]
    - name: Zero
      type: triangle
      params: [-3, 0, 3]
    - name: Positive
      type: trapezoid
      params: [-1.0241179572323045, 3.613668791028405, 10, 10]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0.04545217653267931, 0.061422871236510176, 0.2910203723824087, 0.5078328932744537]
    - name: Medium
      type: triangle
      params: [0.40002609752779184, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.449246693446985, 0.75, 0.9936162223796151, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {b_threat: High}
  - if: {abs_d_v_m: Low, v_z_mps: Positive}
    then: {b_threat: High}
  - if: {abs_d_v_m: Medium, v_z_mps: Negative}
    then: {b_threat: Low}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {b_threat: High}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {b_threat: Low}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {b_threat: Low}
  - if: {abs_d_v_m: High, v_z_mps: Positive}
    then: {b_threat: Medium}
- name: B3
  description: 'altitude change: the sense, scaled by the threat'
  inputs:
  - name: b_sense
    universe: [-1, 1]
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.0556499298699213, -1, -0.4404602293847353, -0.1659784107171823]
    - name: Zero
      type: triangle
      params: [-0.5341226022331984, 0, 0.5618849608663022]
    - name: Climb
      type: trapezoid
      params: [0, 0.4139671497121662, 0.6714905891804888, 0.9915482010396208]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.07503389340910498, 0.013490386246072473, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.13543211281710146, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 0.9344006304597822, 1.0846868282922313]
  outputs:
  - name: dh_ca_m
    universe: [-150, 150]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-150, -150, -47.50223067911125, 0]
    - name: Zero
      type: triangle
      params: [-68.95745689985962, 53.50180500153044, 90.52767605804893]
    - name: Up
      type: trapezoid
      params: [-13.946444605266127, 75, 150, 165.5096679314074]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_sense: Descend, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Descend, b_threat: Medium}
    then: {dh_ca_m: Down}
  - if: {b_sense: Descend, b_threat: High}
    then: {dh_ca_m: Down}
  - if: {b_sense: Zero, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Zero, b_threat: Medium}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Zero, b_threat: High}
    then: {dh_ca_m: Down}
  - if: {b_sense: Climb, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Climb, b_threat: Medium}
    then: {dh_ca_m: Up}
  - if: {b_sense: Climb, b_threat: High}
    then: {dh_ca_m: Zero}
- name: B4
  description: slow the vertical closure when threatening
  inputs:
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.04353119939264601, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.7794922795747078]
    - name: High
      type: trapezoid
      params: [0.4660515705520866, 0.7726704284966849, 1, 1]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-11.348350019818561, -10, -2.110720557249432, 0]
    - name: Zero
      type: triangle
      params: [-3.3399481728546165, 0, 1.50923110726785]
    - name: Positive
      type: trapezoid
      params: [2.9450996807779335, 3.398827551176627, 9.296512422133558, 10]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-5, -4.287860527647068, -2.5, 0.7622974497258682]
    - name: Zero
      type: triangle
      params: [-2.5, 0, 2.5]
    - name: Increase
      type: trapezoid
      params: [0, 2.5312302437154908, 5, 5.106451064117147]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_threat: Low, v_z_mps: Negative}
    then: {dvz_ca_mps: Increase}
  - if: {b_threat: Low, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Low, v_z_mps: Positive}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Positive}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: High, v_z_mps: Negative}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: High, v_z_mps: Zero}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: High, v_z_mps: Positive}
    then: {dvz_ca_mps: Decrease}
- name: C1
  description: 'horizontal urgency: close and closing'
  inputs:
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 81.28165072332355, 300, 600]
    - name: Medium
      type: triangle
      params: [232.92792620945488, 624.3714750284803, 1044.336342147017]
    - name: High
      type: trapezoid
      params: [441.1538094597841, 943.827636122781, 1200, 1200]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-60, -49.37132507315831, -20, 0]
    - name: Zero
      type: triangle
      params: [-20, 6.420543690678345, 17.55520814227945]
    - name: Positive
      type: trapezoid
      params: [0, 23.683344251210688, 62.9733051430777, 67.47815912229181]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.06574147366798178, 0.09109094660746933, 0.23620140121057384, 0.6098020135337389]
    - name: Medium
      type: triangle
      params: [0.2174683676652607, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 0.9231587606874349, 1.0628258174582679]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_h_m: Low, v_x_mps: Negative}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Low, v_x_mps: Zero}
    then: {c_h_urgency: High}
  - if: {d_h_m: Low, v_x_mps: Positive}
    then: {c_h_urgency: High}
  - if: {d_h_m: Medium, v_x_mps: Negative}
    then: {c_h_urgency: Low}
  - if: {d_h_m: Medium, v_x_mps: Zero}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Medium, v_x_mps: Positive}
    then: {c_h_urgency: High}
  - if: {d_h_m: High, v_x_mps: Negative}
    then: {c_h_urgency: Low}
  - if: {d_h_m: High, v_x_mps: Zero}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: High, v_x_mps: Positive}
    then: {c_h_urgency: Medium}
- name: C2
  description: 'vertical dominance: already apart vertically and not closing'
  inputs:
  - name: abs_d_v_m
    universe: [0, 300]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 61.731878348732906, 150]
    - name: Medium
      type: triangle
      params: [82.18629801648092, 150, 225]
    - name: High
      type: trapezoid
      params: [150, 208.7343333284894, 285.4761729680248, 300]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10, -9.688671212119635, -3.7547209749728983, 0]
    - name: Zero
      type: triangle
      params: [-4.114708302529776, 0, 2.397948589675913]
    - name: Positive
      type: trapezoid
      params: [0, 3.710854296859152, 10, 10]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.4202495891326033, 0.43041081402483544]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.8613009961671321]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 0.920704237333671, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Positive}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Medium, v_z_mps: Negative}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Positive}
    then: {c_v_dominance: Medium}
- name: C3
  description: W_h, the horizontal weight; W_v = 1 - W_h
  inputs:
  - name: c_h_urgency
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.004830701835336648, 0, 0.25, 0.5569352214780351]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.7113008547835391]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 0.9382232872485237, 0.9972279405145785]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.1007262866224086, 0, 0.35629226008818027, 0.4331702429210459]
    - name: Medium
      type: triangle
      params: [0.32674255424517207, 0.4719897137491562, 0.7163610441083934]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 0.9389411081531086, 1]
  outputs:
  - name: w_h
    universe: [0, 1]
    default: 0.5
    terms:
    - name: Low
      type: trapezoid
      params: [0.032151150460086576, 0.0786202376512695, 0.31891224671980223, 0.5]
    - name: Medium
      type: triangle
      params: [0.25775347739336185, 0.5, 0.7409771817665661]
    - name: High
      type: trapezoid
      params: [0.5, 0.6954505897649504, 0.9877126748353018, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {c_h_urgency: Low, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Low, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: Low, c_v_dominance: High}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: High}
