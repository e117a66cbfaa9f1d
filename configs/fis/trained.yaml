format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: release4.yaml
  seed: 1
  generations: 40
  selected_generation: 30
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
    alone_weight: 1.0
  fitness: {name: normalised, start: 5.516168, best: 4.923914}
  training_scenarios: {count: 60, sha256: 2562da12551ecbfe20d9704c3aa0640cd435eee97d77552042c0bb8b68e3b3d9}
  alone_scenarios: [paper-head-on.yaml]
  validation:
    generation: 30
    encounters: 100
    nmac: 14
    nmac_without: 100
    risk_ratio: 0.14
    induced_nmac: 0
    collisions: 16
    median_extra_path_pct: 4.747692854105747
    fitness: 3.930480591486513
  command: fisra train --scenarios configs/scenarios/train --validation configs/scenarios/validation --start configs/fis/release4.yaml
    --seed 1 --generations 40 --population 24 --workers 2 --out configs/fis/trained.yaml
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
      params: [-173.06095509954213, -153.84162947132836, -60, -12.769039578453302]
    - name: Ahead
      type: triangle
      params: [-60, 0, 64.71856800850908]
    - name: Right
      type: trapezoid
      params: [13.566874322539869, 73.92940780833224, 192.49909398122193, 214.91695296446895]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-210.88015679533234, -140.14998919911272, -90, -21.199928902247418]
    - name: Zero
      type: triangle
      params: [-113.16776906510728, 64.1928604648588, 123.91632566211796]
    - name: Positive
      type: trapezoid
      params: [-34.218317225911036, 67.81637892675144, 130.04829367221217, 161.57851227796706]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.1086759842846925, -0.8034683759189317, -0.6286356968535338, 0]
    - name: Zero
      type: triangle
      params: [-0.4007432877180469, -0.016394655827683575, 0.7346485870538499]
    - name: Right
      type: trapezoid
      params: [0, 0.315828498589887, 1.1556414707208256, 1.2019282759628278]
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
    then: {a_geom_sense: Zero}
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
      params: [-252.47612626646156, -180, -142.6977475161422, 3.7882636126350384]
    - name: Zero
      type: triangle
      params: [-90, -20.457718732119982, 51.79947237820429]
    - name: Positive
      type: trapezoid
      params: [-62.20629906938895, 101.59786867146495, 159.97689016432506, 222.1670215729347]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 129.4197743535029, 294.9201482874446, 604.9861500599429]
    - name: Medium
      type: triangle
      params: [300, 621.0125744753686, 971.2254835279948]
    - name: High
      type: trapezoid
      params: [528.4783032588268, 832.5131477578846, 912.7898499249392, 1068.8496527729458]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.19217399488630976, 0.0009541506494882349, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.3031410222454777, 0.5, 0.75]
    - name: High
      type: trapezoid
      params: [0.39699661451849005, 0.75, 0.9874860061345165, 1.170853609964625]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {rel_heading_deg: Negative, d_h_m: Low}
    then: {a_threat: High}
  - if: {rel_heading_deg: Negative, d_h_m: Medium}
    then: {a_threat: Low}
  - if: {rel_heading_deg: Negative, d_h_m: High}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: Low}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: Medium}
    then: {a_threat: Medium}
  - if: {rel_heading_deg: Zero, d_h_m: High}
    then: {a_threat: Medium}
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
      params: [-1.1383723974548676, -0.7457234454441146, -0.6724028823077881, 0.0006188451869640213]
    - name: Zero
      type: triangle
      params: [-0.5, 0.22961884192025273, 0.3642387962233151]
    - name: Right
      type: trapezoid
      params: [-0.04162733420864909, 0.803033454884317, 0.9120298348499296, 1.0742545665349088]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-221.42431237471195, -166.32803487622024, -110.92303905133579, 16.807008126830937]
    - name: Zero
      type: triangle
      params: [-66.079742902123, 3.91802430737254, 85.97320759770105]
    - name: Positive
      type: trapezoid
      params: [-63.513883604278476, 90, 141.0578797329544, 191.40869806882358]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.1208462732284086, -0.9517705126768429, -0.5, -0.29564770754707376]
    - name: Zero
      type: triangle
      params: [-0.5, 0, 0.5934469306198626]
    - name: Right
      type: trapezoid
      params: [0.0025918495541890803, 0.7071298982014143, 1, 1.1041374278372458]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_geom_sense: Left, desired_turn_deg: Negative}
    then: {a_sense: Left}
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
    then: {a_sense: Left}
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
      params: [-1.0747407833515539, -1, -0.5682844511317287, 0.05858115018553356]
    - name: Zero
      type: triangle
      params: [-0.7690283090097414, -0.3341794035113407, 0.21272884632006947]
    - name: Right
      type: trapezoid
      params: [-0.09795756605162322, 0.5, 0.749518504277155, 0.889985791661123]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [19.301384039641185, 30.978513160361395, 163.54347565600125, 665.810703403806]
    - name: Medium
      type: triangle
      params: [360.95611647881384, 658.9764432163931, 859.2669538007742]
    - name: High
      type: trapezoid
      params: [600, 954.478800608919, 1200, 1211.0413288983218]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-90, -90, -64.2222097871431, -7.7200507286179025]
    - name: Zero
      type: triangle
      params: [-50.35014617689477, 5.704003460555712, 45]
    - name: Right
      type: trapezoid
      params: [18.764544517179196, 55.22841292329503, 82.65419203194526, 89.87104516640507]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_sense: Left, d_h_m: Low}
    then: {dpsi_ca_deg: Left}
  - if: {a_sense: Left, d_h_m: Medium}
    then: {dpsi_ca_deg: Left}
  - if: {a_sense: Left, d_h_m: High}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Zero, d_h_m: Low}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Zero, d_h_m: Medium}
    then: {dpsi_ca_deg: Left}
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
      params: [0, 0.02508490511165826, 0.3072450910738696, 0.5683875782038497]
    - name: Medium
      type: triangle
      params: [0.2716303450536308, 0.37074382728115557, 0.7954532821682359]
    - name: High
      type: trapezoid
      params: [0.3674269342309546, 0.75, 0.9882602913045859, 1]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-66.0661797534457, -62.55371384964761, -20.822458705120376, -15.803033671747999]
    - name: Zero
      type: triangle
      params: [-24.88389679675633, 10.669379084525545, 18.226164167016307]
    - name: Positive
      type: trapezoid
      params: [-3.230935086521755, 0.4544441442201901, 47.94076172186076, 57.722980491167625]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-11.292392156921286, -9.242573095089154, -3.0860143605822454, -3.073189993693409]
    - name: Zero
      type: triangle
      params: [-5, 0.15145906445144314, 6.739611510301464]
    - name: Increase
      type: trapezoid
      params: [0.9789906591882838, 6.465487779773188, 10.241374102481021, 10.413210817786595]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_threat: Low, v_x_mps: Negative}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: Low, v_x_mps: Zero}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Low, v_x_mps: Positive}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Negative}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: Medium, v_x_mps: Zero}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: Medium, v_x_mps: Positive}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: High, v_x_mps: Negative}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: High, v_x_mps: Zero}
    then: {dvx_ca_mps: Increase}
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
      params: [-353.62860731804415, -353.62860731804415, -60, 36.1902734183526]
    - name: Level
      type: triangle
      params: [-213.24077898766802, 0, 62.36711746293384]
    - name: Below
      type: trapezoid
      params: [16.14095295837283, 66.28396849292227, 340.7796118966224, 355.68929651737614]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-210.42729143294713, -210.42729143294713, -78.19993041847074, 0]
    - name: Zero
      type: triangle
      params: [-95.1183245951521, -86.93725494491653, 8.886256533629606]
    - name: Positive
      type: trapezoid
      params: [0, 50.60986005072119, 184.71229757446636, 226.59084819897248]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.133031955285971, -0.8786043210932811, -0.5, -0.0896376553995629]
    - name: Zero
      type: triangle
      params: [-0.6220697325376391, 0.027372074630467286, 0.5]
    - name: Climb
      type: trapezoid
      params: [-0.12257216393613901, 0.5876317342968846, 1.0004138330854078, 1.012755875416682]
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
    then: {b_sense: Zero}
- name: B2
  description: vertical threat from separation and vertical closure
  inputs:
  - name: abs_d_v_m
    universe: [0, 300]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-4.119456913385383, -4.119456913385383, 38.56291899808804, 150]
    - name: Medium
      type: triangle
      params: [79.96970855290147, 130.50395174293735, 225]
    - name: High
      type: trapezoid
      params: [163.2057731942211, 207.94873328481575, 300.50112810471956, 302.34382359968623]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.703981189964203, -10, -4.801629637628169, 0.5977137140483961]
    - name: Zero
      type: triangle
      params: [-1.648426733489912, 2.7539960583482914, 2.8406307845799965]
    - name: Positive
      type: trapezoid
      params: [1.1018685565441424, 1.83055074849998, 9.235328348809857, 12.051796442238532]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.024144288015673112, 0.06528661949527613, 0.25, 0.5156182203954236]
    - name: Medium
      type: triangle
      params: [0.27912439066509276, 0.4526996565995663, 0.759716855784035]
    - name: High
      type: trapezoid
      params: [0.4218405128560912, 0.7361874631648861, 1.0762133577610449, 1.0825015110704725]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {b_threat: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Low, v_z_mps: Positive}
    then: {b_threat: High}
  - if: {abs_d_v_m: Medium, v_z_mps: Negative}
    then: {b_threat: High}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {b_threat: Low}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {b_threat: High}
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
      params: [-1.0705609349567144, -1, -0.4497748702562985, -0.2275362143632629]
    - name: Zero
      type: triangle
      params: [-0.5, -0.03754561811715096, 0.4243715853949509]
    - name: Climb
      type: trapezoid
      params: [0.06080522788130538, 0.5185346484553146, 0.7441076139115268, 0.7926123506134262]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.13599959087070929, -0.06685477479985372, 0.3365532350843892, 0.575482799010648]
    - name: Medium
      type: triangle
      params: [0.20322775604315937, 0.5, 0.6032115671828474]
    - name: High
      type: trapezoid
      params: [0.3942311083904022, 0.8183963443509649, 0.8709573037083128, 1.1225946671063691]
  outputs:
  - name: dh_ca_m
    universe: [-150, 150]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-167.07845822590576, -117.2362755538748, -50.33107500804316, -7.863461978185518]
    - name: Zero
      type: triangle
      params: [-75, -1.7904906023896014, 86.46034145708937]
    - name: Up
      type: trapezoid
      params: [23.325965463626915, 90.46322141790648, 139.37090392729988, 194.46054517751057]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_sense: Descend, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Descend, b_threat: Medium}
    then: {dh_ca_m: Down}
  - if: {b_sense: Descend, b_threat: High}
    then: {dh_ca_m: Up}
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
    then: {dh_ca_m: Up}
- name: B4
  description: slow the vertical closure when threatening
  inputs:
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.2760915508740603, 0.0319905560088408, 0.3270460285736878, 0.4786970217079276]
    - name: Medium
      type: triangle
      params: [0.14069792718076368, 0.5569394708939492, 0.75]
    - name: High
      type: trapezoid
      params: [0.3834257492916086, 0.75, 1, 1.0688174656996605]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.89992996646826, -9.222544743361532, -5.481523677560858, 2.510155913012827]
    - name: Zero
      type: triangle
      params: [-4.9712333258927695, 2.5866572089402706, 3.8208493710540736]
    - name: Positive
      type: trapezoid
      params: [0.6196460062724602, 1.939822079270682, 10.888933493176637, 13.610338028894676]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-4.114429502260099, -3.895511093125858, -2.5, 0]
    - name: Zero
      type: triangle
      params: [-2.2085278319785555, -0.4912498073569088, 2.682285058704841]
    - name: Increase
      type: trapezoid
      params: [0.7224003653865928, 3.0869737685000738, 4.592876565566277, 5.636888931994268]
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
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: Medium, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Positive}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: High, v_z_mps: Negative}
    then: {dvz_ca_mps: Increase}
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
      params: [22.30768936292425, 57.707408727332385, 407.6776849994969, 600]
    - name: Medium
      type: triangle
      params: [328.221032996592, 580.7916274355712, 878.0166881008389]
    - name: High
      type: trapezoid
      params: [499.90919770829186, 841.8679450790019, 1128.386600897087, 1375.225407868437]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-71.4243338259365, -70.4617107037638, -19.074031821531904, 55.87263617038613]
    - name: Zero
      type: triangle
      params: [-5.067878756336915, 1.7289445566842652, 32.242479799524254]
    - name: Positive
      type: trapezoid
      params: [0, 14.402058674329462, 59.66077916182632, 60]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0.022654862755078754, 0.12329052767386572, 0.20004935002501156, 0.6140382082311538]
    - name: Medium
      type: triangle
      params: [0.3215728808360369, 0.5, 0.7785105779336621]
    - name: High
      type: trapezoid
      params: [0.602327062861239, 0.6966746965911681, 0.8731530382548999, 1.1446859520497665]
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
    then: {c_h_urgency: High}
  - if: {d_h_m: Medium, v_x_mps: Zero}
    then: {c_h_urgency: Low}
  - if: {d_h_m: Medium, v_x_mps: Positive}
    then: {c_h_urgency: Low}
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
      params: [-19.02194145604313, 0, 91.26157214715104, 143.9238258523597]
    - name: Medium
      type: triangle
      params: [51.577604844781916, 154.4476940673129, 206.2919025705132]
    - name: High
      type: trapezoid
      params: [212.3771545833718, 217.40009340013935, 245.1640077122336, 300]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.414845483863013, -8.769698209439145, -6.693105009826717, -0.9576107254592814]
    - name: Zero
      type: triangle
      params: [-3.7489707185459755, 0.40137807346804155, 1.6333048706458055]
    - name: Positive
      type: trapezoid
      params: [0, 1.2938852139047579, 10, 10.470949599187927]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.025819817114838866, 0.14969307790662761, 0.3845652204710752, 0.5961636423495531]
    - name: Medium
      type: triangle
      params: [0.20276687146051922, 0.5954745525679248, 0.6816939648346176]
    - name: High
      type: trapezoid
      params: [0.5627435103963037, 0.7429023138455733, 0.923205603040267, 1.0960829276929336]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {c_v_dominance: Low}
  - if: {abs_d_v_m: Low, v_z_mps: Positive}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Negative}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: High, v_z_mps: Positive}
    then: {c_v_dominance: Low}
- name: C3
  description: W_h, the horizontal weight; W_v = 1 - W_h
  inputs:
  - name: c_h_urgency
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.10165359637356383, -0.050971540428448495, 0.3614027511895771, 0.5569352214780351]
    - name: Medium
      type: triangle
      params: [0.14748379054532104, 0.4858803231313978, 0.9218369440274572]
    - name: High
      type: trapezoid
      params: [0.5, 0.75, 1.0716181615459168, 1.3419321288943822]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.02774479738212647, 0.05726606373325432, 0.20511246050645002, 0.4789069742193747]
    - name: Medium
      type: triangle
      params: [0.26075944568983617, 0.45040041349652354, 0.7521304148667013]
    - name: High
      type: trapezoid
      params: [0.4859722496738809, 0.5864690158653577, 0.8550693503415572, 0.8629799618235918]
  outputs:
  - name: w_h
    universe: [0, 1]
    default: 0.5
    terms:
    - name: Low
      type: trapezoid
      params: [-0.10683697200237696, -0.09240915669718117, 0.25, 0.49923866261462707]
    - name: Medium
      type: triangle
      params: [0.25, 0.47505783690449505, 0.9158144682718147]
    - name: High
      type: trapezoid
      params: [0.4172705926890368, 0.75, 0.9377609142486188, 1]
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
    then: {w_h: Medium}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: Medium}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: Medium}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: Medium}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: High}
