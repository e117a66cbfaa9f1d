format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: manual.yaml
  seed: 1
  generations: 40
  selected_generation: 40
  ga:
    library: deap 1.4
    population: 24
    generations: 40
    cxpb: 0.6
    mutpb: 0.5
    indpb: 0.08
    sigma_frac: 0.06
    tournament: 3
    elite: 2
    fitness: normalised
    validate_every: 5
    seed_output: w_h
  fitness: {name: normalised, start: 7.493988, best: 5.237031}
  training_scenarios: {count: 60, sha256: dffde0a8fb3d76313685bfa1d74266a5f8ccea651d974fcbc56fbaf697be41b6}
  validation:
    generation: 40
    encounters: 100
    nmac: 14
    nmac_without: 100
    risk_ratio: 0.14
    induced_nmac: 0
    collisions: 16
    median_extra_path_pct: 2.874652363104426
    fitness: 4.103952816559566
  command: fisra train --scenarios configs/scenarios/train --validation configs/scenarios/validation --seed 1 --generations
    40 --population 24 --workers 2 --out configs/fis/trained.yaml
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
      params: [-180, -173.6050331334503, -60, 7.854091940226277]
    - name: Ahead
      type: triangle
      params: [-60, 0, 60]
    - name: Right
      type: trapezoid
      params: [-31.332540154884615, 17.31457796517645, 213.40058640085243, 216.6067802558671]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -176.9667417547759, -90, -12.246698424475579]
    - name: Zero
      type: triangle
      params: [-90, -11.168858501508556, 89.68450487287937]
    - name: Positive
      type: trapezoid
      params: [-29.635488152182013, 90, 180, 221.63264184557937]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -0.9161333866291277, -0.5, 0.14698843962138275]
    - name: Zero
      type: triangle
      params: [-0.4938460487513023, -0.03801689736620173, 0.43492881283297014]
    - name: Right
      type: trapezoid
      params: [0, 0.4541528891866042, 1, 1.1241565114644203]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {bearing_deg: Left, rel_heading_deg: Negative}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Left, rel_heading_deg: Zero}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Left, rel_heading_deg: Positive}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Ahead, rel_heading_deg: Negative}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Ahead, rel_heading_deg: Zero}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Ahead, rel_heading_deg: Positive}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Right, rel_heading_deg: Negative}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Right, rel_heading_deg: Zero}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Right, rel_heading_deg: Positive}
    then: {a_geom_sense: Zero}
- name: A2
  description: 'the paper''s Table 1: horizontal threat from relative heading and distance'
  inputs:
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -161.81526346440234, -90, 13.159293399788424]
    - name: Zero
      type: triangle
      params: [-90, -32.83315991753811, 87.18894134917687]
    - name: Positive
      type: trapezoid
      params: [0, 90, 196.87275575202202, 205.90674202649714]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 300, 570.5891845906134]
    - name: Medium
      type: triangle
      params: [310.9018148419261, 600, 690.3503657535807]
    - name: High
      type: trapezoid
      params: [640.9045650637039, 770.2288425499005, 1163.0737494729738, 1200]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.052588537331652835, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.4420899311286152, 0.8586047691156738]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 0.9923043107564467, 1.103982886870285]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {rel_heading_deg: Negative, d_h_m: Low}
    then: {a_threat: High}
  - if: {rel_heading_deg: Negative, d_h_m: Medium}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Negative, d_h_m: High}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: Low}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: Medium}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Zero, d_h_m: High}
    then: {a_threat: High}
  - if: {rel_heading_deg: Positive, d_h_m: Low}
    then: {a_threat: Low}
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
      params: [-1, -1, -0.5, 0]
    - name: Zero
      type: triangle
      params: [-0.442305009635502, -0.02823812219126033, 0.40787556508923306]
    - name: Right
      type: trapezoid
      params: [0.0011264492423000887, 0.5, 1.129402061225052, 1.2565326655829623]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-180, -127.80204074019711, -90, -23.224615094748756]
    - name: Zero
      type: triangle
      params: [-99.76734470667058, 0, 51.037218164910435]
    - name: Positive
      type: trapezoid
      params: [-7.220811298417639, 104.89477611407797, 160.5594424222495, 180]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -1, -0.5, -0.30742467485127556]
    - name: Zero
      type: triangle
      params: [-0.5177710779315432, -0.08493124792850426, 0.5]
    - name: Right
      type: trapezoid
      params: [0.012162566246340004, 0.5, 0.9131590379190647, 0.971549477168692]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_geom_sense: Left, desired_turn_deg: Negative}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Left, desired_turn_deg: Zero}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Positive}
    then: {a_sense: Right}
  - if: {a_geom_sense: Zero, desired_turn_deg: Negative}
    then: {a_sense: Left}
  - if: {a_geom_sense: Zero, desired_turn_deg: Zero}
    then: {a_sense: Right}
  - if: {a_geom_sense: Zero, desired_turn_deg: Positive}
    then: {a_sense: Right}
  - if: {a_geom_sense: Right, desired_turn_deg: Negative}
    then: {a_sense: Right}
  - if: {a_geom_sense: Right, desired_turn_deg: Zero}
    then: {a_sense: Left}
  - if: {a_geom_sense: Right, desired_turn_deg: Positive}
    then: {a_sense: Zero}
- name: A3
  description: 'heading change: the sense, larger when close'
  inputs:
  - name: a_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1.1304543301853436, -1, -0.5, 0.01110785957513416]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Right
      type: trapezoid
      params: [0, 0.4696924834548627, 0.9159395166137352, 1.0555147300014274]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 15.749079637810429, 346.9049408457498, 416.8936910854458]
    - name: Medium
      type: triangle
      params: [150.70967621982783, 600.2478651225933, 900]
    - name: High
      type: trapezoid
      params: [653.1453741413417, 900, 1200, 1378.865320668806]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-93.2740664758709, -90, -45, -7.621386948812379]
    - name: Zero
      type: triangle
      params: [-45, 0, 30.428716031919894]
    - name: Right
      type: trapezoid
      params: [0, 38.98284558961771, 90, 90]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_sense: Left, d_h_m: Low}
    then: {dpsi_ca_deg: Zero}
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
      params: [-0.07137517008340864, 0, 0.3193211401614393, 0.45513589683412414]
    - name: Medium
      type: triangle
      params: [0.13748239913684307, 0.5390759005138205, 0.712532523435534]
    - name: High
      type: trapezoid
      params: [0.5, 0.7866039973779537, 1.011986090549131, 1.0379400795935494]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-60, -55.605819119309444, -21.791998003730455, 7.614254562873121]
    - name: Zero
      type: triangle
      params: [-20, 0, 22.166134260711093]
    - name: Positive
      type: trapezoid
      params: [2.4512624547900255, 20, 60, 60]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-10.712135520135275, -8.259208514176875, -2.865800643588915, 1.6404726573546085]
    - name: Zero
      type: triangle
      params: [-3.54813408747128, 0.7232693315362829, 5.722376569491798]
    - name: Increase
      type: trapezoid
      params: [0, 5, 6.832820575003, 10]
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
    then: {dvx_ca_mps: Zero}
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
      params: [-290.1039134777157, -272.2927071745253, -96.46965297930299, 0]
    - name: Level
      type: triangle
      params: [-60, 17.75852810603571, 87.45931582126539]
    - name: Below
      type: trapezoid
      params: [3.3310286122757304, 60, 231.5632398290143, 248.73749247925957]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-240.5231215986313, -177.77789530975122, -50, 0]
    - name: Zero
      type: triangle
      params: [-50, 50, 96.6765913384803]
    - name: Positive
      type: trapezoid
      params: [-31.08497669136256, 50, 197.5188691509296, 210.620225195429]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1, -0.8447796416659523, -0.36249723642093507, 0.09210388596721841]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5]
    - name: Climb
      type: trapezoid
      params: [-0.021552204199404526, 0.5528577318751658, 1.1202466152093373, 1.204929840782599]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_v_m: Above, dh_target_m: Negative}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Zero}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Positive}
    then: {b_sense: Climb}
  - if: {d_v_m: Level, dh_target_m: Negative}
    then: {b_sense: Zero}
  - if: {d_v_m: Level, dh_target_m: Zero}
    then: {b_sense: Climb}
  - if: {d_v_m: Level, dh_target_m: Positive}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Negative}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Zero}
    then: {b_sense: Descend}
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
      params: [0, 6.5796406111010075, 75, 201.86336980413643]
    - name: Medium
      type: triangle
      params: [75, 150, 225]
    - name: High
      type: trapezoid
      params: [175.11171019315387, 243.34277093235872, 296.91833010358096, 317.1002537661966]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-11.766705569837548, -11.000686171022647, -2.5686483419425827, 0]
    - name: Zero
      type: triangle
      params: [-1.8521309156258265, 0, 3]
    - name: Positive
      type: trapezoid
      params: [0.288889849386386, 3.488198857182586, 9.64036209761834, 12.784705059071765]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.01085354479606416, 0.07311182627554766, 0.27790696524943603, 0.4145226642651294]
    - name: Medium
      type: triangle
      params: [0.40971921123443905, 0.40971921123443905, 0.827648194614174]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 0.9336983964982164, 0.9719195443807682]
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
    then: {b_threat: High}
  - if: {abs_d_v_m: High, v_z_mps: Positive}
    then: {b_threat: High}
- name: B3
  description: 'altitude change: the sense, scaled by the threat'
  inputs:
  - name: b_sense
    universe: [-1, 1]
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.052098241004973, -1.026292659069861, -0.2298347088117242, 0.04256167020032708]
    - name: Zero
      type: triangle
      params: [-0.5520534176795092, 0, 0.628405282074912]
    - name: Climb
      type: trapezoid
      params: [-0.06133009529950691, 0.7203405103145504, 0.9273161044533978, 1.0009944315666879]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.05584116874376212, 0.0773989516312528, 0.2690942551336003, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.6874322146839736]
    - name: High
      type: trapezoid
      params: [0.5, 0.7409723451813601, 0.9927854292944145, 0.9957079386794718]
  outputs:
  - name: dh_ca_m
    universe: [-150, 150]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-150, -129.716723328392, -77.53007848686734, 23.847067259582442]
    - name: Zero
      type: triangle
      params: [-123.14802870791294, -27.710688901676825, 84.1793245988845]
    - name: Up
      type: trapezoid
      params: [0, 73.58983885815714, 150, 150]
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
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: Medium}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Zero, b_threat: High}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Climb, b_threat: Low}
    then: {dh_ca_m: Up}
  - if: {b_sense: Climb, b_threat: Medium}
    then: {dh_ca_m: Up}
  - if: {b_sense: Climb, b_threat: High}
    then: {dh_ca_m: Up}
- name: B4
  description: slow the vertical closure when threatening
  inputs:
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.0648032573591154, 0.1666514372427648, 0.6529360995977657]
    - name: Medium
      type: triangle
      params: [0.2902714903899954, 0.5989792502583681, 0.6365316794607494]
    - name: High
      type: trapezoid
      params: [0.5116761725203561, 0.7895076462515398, 0.8717127489876177, 1.0363092541051928]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.236409097650824, -10, -3, 0.15337320939496601]
    - name: Zero
      type: triangle
      params: [-3, 0.6868236583301794, 3]
    - name: Positive
      type: trapezoid
      params: [-1.9026026172631703, 2.7048840207094083, 8.316265836065458, 9.399509940771823]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-5, -4.193654136652812, -2.8912076236376563, -0.19906179594600287]
    - name: Zero
      type: triangle
      params: [-2.5, -0.36114731461622895, 2.203437865439205]
    - name: Increase
      type: trapezoid
      params: [0, 2.5, 5, 6.5049588682737065]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_threat: Low, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Low, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Low, v_z_mps: Positive}
    then: {dvz_ca_mps: Increase}
  - if: {b_threat: Medium, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Positive}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: High, v_z_mps: Negative}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: High, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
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
      params: [0, 0, 300, 573.2409214154501]
    - name: Medium
      type: triangle
      params: [210.3864882093792, 477.62461200139427, 872.9968213729952]
    - name: High
      type: trapezoid
      params: [541.7425816833996, 900, 1182.6622419366572, 1218.4934679538173]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-67.32135984864662, -60, -20, 0]
    - name: Zero
      type: triangle
      params: [-15.775482799441466, 0, 19.628902085440583]
    - name: Positive
      type: trapezoid
      params: [-3.22240067522966, 20, 59.466636092324755, 66.13809469721949]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.20548159639491204, 0.013832683451513096, 0.1596840527191576, 0.41875182610640016]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.7563477208375098]
    - name: High
      type: trapezoid
      params: [0.4833640349522053, 0.753276757619217, 1, 1.2061302029780143]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_h_m: Low, v_x_mps: Negative}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Low, v_x_mps: Zero}
    then: {c_h_urgency: High}
  - if: {d_h_m: Low, v_x_mps: Positive}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Medium, v_x_mps: Negative}
    then: {c_h_urgency: Low}
  - if: {d_h_m: Medium, v_x_mps: Zero}
    then: {c_h_urgency: Medium}
  - if: {d_h_m: Medium, v_x_mps: Positive}
    then: {c_h_urgency: High}
  - if: {d_h_m: High, v_x_mps: Negative}
    then: {c_h_urgency: Low}
  - if: {d_h_m: High, v_x_mps: Zero}
    then: {c_h_urgency: Low}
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
      params: [0, 11.859451171111674, 75, 155.82175632884758]
    - name: Medium
      type: triangle
      params: [75.25989777693893, 150, 225.02402385675367]
    - name: High
      type: trapezoid
      params: [122.07917907931154, 202.49884872000783, 253.91143677893683, 300]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-11.683516963195991, -10.018909944253982, -3, 2.221601856395615]
    - name: Zero
      type: triangle
      params: [-3.580203972849096, 0, 3]
    - name: Positive
      type: trapezoid
      params: [0, 3.1599212684351548, 9.712723553400672, 10]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0, 0.14195846718169147, 0.49471433553703215]
    - name: Medium
      type: triangle
      params: [0.25, 0.42853047919828147, 0.7266044138421602]
    - name: High
      type: trapezoid
      params: [0.567643237137857, 0.7106149968711402, 0.9870104375070393, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Positive}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Medium, v_z_mps: Negative}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {c_v_dominance: Low}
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
      params: [0, 0, 0.32075926124267806, 0.5918466444591198]
    - name: Medium
      type: triangle
      params: [0.25, 0.5529516414985874, 0.8310150184239162]
    - name: High
      type: trapezoid
      params: [0.6388257048486239, 0.6989239198925481, 1, 1.0249261844887554]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.012292749761235388, 0.01946527212957033, 0.1870845769645853, 0.4811787037195931]
    - name: Medium
      type: triangle
      params: [0.306710974298819, 0.5, 0.7812968269348695]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1, 1.0638681266750776]
  outputs:
  - name: w_h
    universe: [0, 1]
    default: 0.5
    terms:
    - name: Low
      type: trapezoid
      params: [0, 0.04951175049216299, 0.25, 0.6924674993553883]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.7104421873222126]
    - name: High
      type: trapezoid
      params: [0.5115024171710036, 0.6924353188193852, 0.9694273792224934, 1]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {c_h_urgency: Low, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Low, c_v_dominance: Medium}
    then: {w_h: Low}
  - if: {c_h_urgency: Low, c_v_dominance: High}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: Low}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: High}
