format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: release21-wide.yaml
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
    override_weight: 1.0
    batch: 32
  fitness: {name: normalised, start: 9.75783, best: 9.645805}
  training_scenarios: {count: 560, sha256: c3e2bd63587c5fe700df487ca652c8dfe30c6934390620cacb6f61241f721d64}
  alone_scenarios: [alone-00000.yaml, alone-00001.yaml, alone-00002.yaml, alone-00003.yaml, alone-00004.yaml, alone-00005.yaml,
    alone-00006.yaml, alone-00007.yaml, alone-00008.yaml, alone-00009.yaml, alone-00010.yaml, alone-00011.yaml, alone-00012.yaml,
    alone-00013.yaml, alone-00014.yaml, alone-00015.yaml, alone-00016.yaml, alone-00017.yaml, alone-00018.yaml, alone-00019.yaml,
    paper-head-on.yaml]
  config:
    file: null
    well_clear: true
    well_clear_fis_first: false
    fis_first: true
    fis_reference: desired
  validation:
    generation: 30
    encounters: 150
    nmac: 21
    nmac_without: 150
    risk_ratio: 0.14
    induced_nmac: 0
    collisions: 23
    median_extra_path_pct: 2.820140884488255
    fitness: 6.336775424827683
  command: fisra train --scenarios configs/scenarios/train configs/scenarios/train-mixed configs/scenarios/train-recorded
    --validation configs/scenarios/validation configs/scenarios/validation-recorded --alone configs/scenarios/paper-head-on.yaml
    configs/scenarios/train-alone --start configs/fis/release21-wide.yaml --batch 32 --override-weight 1 --seed 1 --generations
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
      params: [-194.00578758026276, -88.42583171457409, -2.6061524071097306, -2.6061524071097306]
    - name: Ahead
      type: triangle
      params: [-3.20880719924335, -3.20880719924335, 31.427244572113665]
    - name: Right
      type: trapezoid
      params: [30.757898504299362, 60, 140.74449001052102, 251.93142571474107]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-188.4818783730222, -126.47066938575085, -90, -42.71223379000473]
    - name: Zero
      type: triangle
      params: [-166.54416049466224, 123.99744096216294, 124.52415943731552]
    - name: Positive
      type: trapezoid
      params: [-58.58064120906832, 19.265231794889317, 119.96441018793081, 212.1773268266304]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-0.9210651902206795, -0.8034683759189317, -0.5, -0.06659097328995181]
    - name: Zero
      type: triangle
      params: [-0.3125995441850704, 0, 0.6418069815966823]
    - name: Right
      type: trapezoid
      params: [0.00040028802250534345, 0.315828498589887, 1.1304254185304354, 1.2916359965887267]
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
    then: {a_geom_sense: Left}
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
      params: [-241.30680567309318, -152.83808957458007, -68.77592883967228, 0.34508595308814805]
    - name: Zero
      type: triangle
      params: [-37.371843626122164, -27.43329022627959, 19.736406411878654]
    - name: Positive
      type: trapezoid
      params: [10.740319009728157, 143.11201851051675, 168.90203435556816, 222.1670215729347]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-266.87443067755197, -0.5090711568660709, 23.373219598093186, 566.3060566212785]
    - name: Medium
      type: triangle
      params: [276.4065849160994, 748.4200264153338, 1196.4716325693078]
    - name: High
      type: trapezoid
      params: [522.637890028423, 667.0999958898262, 991.9430147856197, 1044.0397120533148]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.2953678602472803, 0.04794085517452784, 0.4193774850916444, 0.5323170447977467]
    - name: Medium
      type: triangle
      params: [0.44065788327843736, 0.4687065982819063, 0.75]
    - name: High
      type: trapezoid
      params: [0.35873176415497415, 0.6570950794808877, 0.9561949944138655, 1.1410985361489454]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {rel_heading_deg: Negative, d_h_m: Low}
    then: {a_threat: Medium}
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
    then: {a_threat: High}
  - if: {rel_heading_deg: Positive, d_h_m: High}
    then: {a_threat: High}
- name: A5
  description: geometry decides the sense; with none, turn the way the target lies
  inputs:
  - name: a_geom_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1.214928368874645, -0.9260698395584916, -0.5489665186255996, -0.07452275003958589]
    - name: Zero
      type: triangle
      params: [-0.3678399058851557, 0.2684919856772269, 0.6588704552138591]
    - name: Right
      type: trapezoid
      params: [0.3208435750008962, 0.790486586577837, 0.9256888428890683, 1.1518923616586205]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-226.2151478778161, -180, -116.33203715143054, 18.5437871512296]
    - name: Zero
      type: triangle
      params: [-51.51086238044266, 3.91802430737254, 95.06055317963126]
    - name: Positive
      type: trapezoid
      params: [-137.0435292812534, 39.23806597540741, 160.24217285651093, 200.05503291961645]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.1400418097939469, -1.0903433151569286, -0.4120994282499523, 0.08549054301185818]
    - name: Zero
      type: triangle
      params: [-0.32440119361054454, 0.22210702796147333, 0.763971347869621]
    - name: Right
      type: trapezoid
      params: [-0.006514715781660012, 0.7071298982014143, 1, 1.2581276182984895]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_geom_sense: Left, desired_turn_deg: Negative}
    then: {a_sense: Right}
  - if: {a_geom_sense: Left, desired_turn_deg: Zero}
    then: {a_sense: Right}
  - if: {a_geom_sense: Left, desired_turn_deg: Positive}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Zero, desired_turn_deg: Negative}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Zero, desired_turn_deg: Zero}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Zero, desired_turn_deg: Positive}
    then: {a_sense: Right}
  - if: {a_geom_sense: Right, desired_turn_deg: Negative}
    then: {a_sense: Left}
  - if: {a_geom_sense: Right, desired_turn_deg: Zero}
    then: {a_sense: Right}
  - if: {a_geom_sense: Right, desired_turn_deg: Positive}
    then: {a_sense: Left}
- name: A3
  description: 'heading change: the sense, larger when close'
  inputs:
  - name: a_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1.0319574344408444, -0.8401003993457371, -0.5821510947276874, -0.1061077413972277]
    - name: Zero
      type: triangle
      params: [-0.7094368849824895, -0.03236718388530582, 0.28415152789241904]
    - name: Right
      type: trapezoid
      params: [0.040558877920836664, 0.5326397895946865, 0.6269995595079033, 1]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [83.18680278849101, 172.94965391946442, 259.938276505405, 750.5681519758116]
    - name: Medium
      type: triangle
      params: [389.96438378236155, 702.501217834261, 765.427030054831]
    - name: High
      type: trapezoid
      params: [606.4024232620716, 1073.1911343261804, 1192.3774904935399, 1218.2695953121759]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-92.95751500049582, -90.19744327448383, -66.3320458849811, -5.734482179122019]
    - name: Zero
      type: triangle
      params: [-60.065408100672414, -13.770798403913265, 47.07479893982982]
    - name: Right
      type: trapezoid
      params: [2.70097587164861, 61.4353111795034, 82.65419203194526, 100.76465320529707]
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
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Zero, d_h_m: Medium}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Zero, d_h_m: High}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: Low}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Right, d_h_m: Medium}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: High}
    then: {dpsi_ca_deg: Left}
- name: A4
  description: slow the closure when the threat is high and closing
  inputs:
  - name: a_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.03294758362715293, 0.20082348988219498, 0.29519882621728977, 0.462409073695627]
    - name: Medium
      type: triangle
      params: [0.3262046989459259, 0.3750945323269588, 0.7954532821682359]
    - name: High
      type: trapezoid
      params: [0.3987289741982838, 0.75, 1.0444294407695243, 1.0722099050758351]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-77.70599175766168, -76.00603621908857, -19.599070286727603, -16.388659636221085]
    - name: Zero
      type: triangle
      params: [-37.1037579442907, 3.50063892797499, 20]
    - name: Positive
      type: trapezoid
      params: [1.5463431748837602, 2.3108986352108785, 41.20659721883817, 53.2945035946951]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-13.171590189498634, -11.266571382585877, -2.518945041191139, -0.3833628500294278]
    - name: Zero
      type: triangle
      params: [-6.930655192124627, 0.08461954098706362, 3.8677763630578665]
    - name: Increase
      type: trapezoid
      params: [0.5028609534069389, 5, 8.867743322587888, 9.215990744143037]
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
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Zero}
    then: {dvx_ca_mps: Zero}
  - if: {a_threat: Medium, v_x_mps: Positive}
    then: {dvx_ca_mps: Decrease}
  - if: {a_threat: High, v_x_mps: Negative}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: High, v_x_mps: Zero}
    then: {dvx_ca_mps: Increase}
  - if: {a_threat: High, v_x_mps: Positive}
    then: {dvx_ca_mps: Increase}
- name: B1
  description: move away vertically; co-altitude follows the target's side
  inputs:
  - name: d_v_m
    universe: [-300, 300]
    unit: m
    terms:
    - name: Above
      type: trapezoid
      params: [-353.62860731804415, -261.0982654651968, 74.86338012271563, 119.00333926310529]
    - name: Level
      type: triangle
      params: [-209.06705325613603, 0, 124.40777771322166]
    - name: Below
      type: trapezoid
      params: [33.318159319510876, 66.28396849292227, 272.11217948104473, 298.3409705066264]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-254.19414910558922, -204.71625031062115, -50, 8.401675303347204]
    - name: Zero
      type: triangle
      params: [-122.64045762980663, -102.13537111159482, 45.07684437224823]
    - name: Positive
      type: trapezoid
      params: [50, 50, 179.60774121630837, 232.92695848546657]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.133031955285971, -1.133031955285971, -0.5, -0.0896376553995629]
    - name: Zero
      type: triangle
      params: [-0.6674101905902834, 0.533093077545758, 0.6764253667888602]
    - name: Climb
      type: trapezoid
      params: [-0.354458886224393, 0.4432113355602039, 0.872279678020951, 0.9905273471798359]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {d_v_m: Above, dh_target_m: Negative}
    then: {b_sense: Descend}
  - if: {d_v_m: Above, dh_target_m: Zero}
    then: {b_sense: Climb}
  - if: {d_v_m: Above, dh_target_m: Positive}
    then: {b_sense: Climb}
  - if: {d_v_m: Level, dh_target_m: Negative}
    then: {b_sense: Climb}
  - if: {d_v_m: Level, dh_target_m: Zero}
    then: {b_sense: Climb}
  - if: {d_v_m: Level, dh_target_m: Positive}
    then: {b_sense: Climb}
  - if: {d_v_m: Below, dh_target_m: Negative}
    then: {b_sense: Zero}
  - if: {d_v_m: Below, dh_target_m: Zero}
    then: {b_sense: Zero}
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
      params: [-20.352832972800545, 10.163940949894304, 15.798752791168706, 175.5239281773132]
    - name: Medium
      type: triangle
      params: [57.497386585230956, 152.18414058954477, 232.67560113958498]
    - name: High
      type: trapezoid
      params: [161.1174101541424, 222.70377568633444, 260.50451874697904, 317.58011128440506]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-12.68713458443975, -12.526008995574738, -3.8823077970977913, 1.2632475364939988]
    - name: Zero
      type: triangle
      params: [-3, 1.1703022762688815, 2.776251211793591]
    - name: Positive
      type: trapezoid
      params: [1.455442955255077, 3.0344443717548897, 9.498195070826188, 16.171944556346737]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0.06267193413619113, 0.10599962280302307, 0.25, 0.43651947261163226]
    - name: Medium
      type: triangle
      params: [0.25485523359485956, 0.44868299271599926, 0.8464388428645615]
    - name: High
      type: trapezoid
      params: [0.3249729408834401, 0.6956865767031242, 0.9656387503753816, 1.2034083641936388]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {abs_d_v_m: Low, v_z_mps: Negative}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Low, v_z_mps: Zero}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Low, v_z_mps: Positive}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Negative}
    then: {b_threat: High}
  - if: {abs_d_v_m: Medium, v_z_mps: Zero}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {b_threat: High}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {b_threat: Medium}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {b_threat: High}
  - if: {abs_d_v_m: High, v_z_mps: Positive}
    then: {b_threat: Low}
- name: B3
  description: 'altitude change: the sense, scaled by the threat'
  inputs:
  - name: b_sense
    universe: [-1, 1]
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.1793778077543025, -1.152104097678876, -0.5477705184896742, -0.25765572691999367]
    - name: Zero
      type: triangle
      params: [-0.6707215675979559, -0.03754561811715096, 0.4545400584105134]
    - name: Climb
      type: trapezoid
      params: [0.2072360435626387, 0.31763736441744855, 0.6714905891804888, 0.8054676196106451]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.03479881460213158, 0.09212289654056952, 0.24433480396660623, 0.5906218498396621]
    - name: Medium
      type: triangle
      params: [0.2900909115262186, 0.535628391010268, 0.5532858087349519]
    - name: High
      type: trapezoid
      params: [0.30217753224761223, 0.7561760284026395, 0.8361438858211869, 1.1307974927351414]
  outputs:
  - name: dh_ca_m
    universe: [-450, 450]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-502.27688246748914, -445.1796630181849, -421.38076932785805, -21.196044197018473]
    - name: Zero
      type: triangle
      params: [-225, 228.92068700845667, 483.54919956898976]
    - name: Up
      type: trapezoid
      params: [104.8931363170483, 251.0100014907, 438.4669308260825, 498.851199257217]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_sense: Descend, b_threat: Low}
    then: {dh_ca_m: Down}
  - if: {b_sense: Descend, b_threat: Medium}
    then: {dh_ca_m: Down}
  - if: {b_sense: Descend, b_threat: High}
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: Low}
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: Medium}
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: High}
    then: {dh_ca_m: Up}
  - if: {b_sense: Climb, b_threat: Low}
    then: {dh_ca_m: Zero}
  - if: {b_sense: Climb, b_threat: Medium}
    then: {dh_ca_m: Down}
  - if: {b_sense: Climb, b_threat: High}
    then: {dh_ca_m: Down}
- name: B4
  description: slow the vertical closure when threatening
  inputs:
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.1638129590531033, 0.03897309751277379, 0.31679389041947426, 0.5437126269045808]
    - name: Medium
      type: triangle
      params: [0.016327906821844936, 0.5966963275165268, 0.75]
    - name: High
      type: trapezoid
      params: [0.5663841247108929, 0.8690536736537553, 1.034684641836481, 1.0688174656996605]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-12.176232350655004, -11.462307507737883, -5.089064861476663, -0.6197152756365932]
    - name: Zero
      type: triangle
      params: [-5.422228412009896, 2.5217638210901225, 4.956159819805839]
    - name: Positive
      type: trapezoid
      params: [-0.024960149146764886, 0.6981745126471761, 10.888933493176637, 14.566476970232715]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-3.4949337284260307, -3.1078892533234397, -1.2068380992739438, 0.6100269472996355]
    - name: Zero
      type: triangle
      params: [-1.2900093574745113, -0.7984574867316989, 3.246066011506349]
    - name: Increase
      type: trapezoid
      params: [1.6172453502625932, 1.6758048066393445, 4.315125743199287, 6.101264903869121]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_threat: Low, v_z_mps: Negative}
    then: {dvz_ca_mps: Decrease}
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
      params: [-156.6953723756497, -56.305103398851344, 531.9397465324382, 600]
    - name: Medium
      type: triangle
      params: [255.41806984067043, 791.1543128423922, 834.1587356380103]
    - name: High
      type: trapezoid
      params: [717.1355734667977, 818.6948000390109, 1137.5702704244306, 1315.0439111508263]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-76.93255017715741, -68.58118080099297, -22.33222670172747, 31.598242531234742]
    - name: Zero
      type: triangle
      params: [8.79857471634571, 16.242092986626893, 45.10337063121044]
    - name: Positive
      type: trapezoid
      params: [0, 23.30781484327823, 48.60682879699317, 60]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.16210078471922432, 0.07928377442426315, 0.1491662500132665, 0.5629935096374459]
    - name: Medium
      type: triangle
      params: [0.2954096780452162, 0.5373665339262558, 0.7936291687058126]
    - name: High
      type: trapezoid
      params: [0.4859762387187618, 0.6605331016501764, 0.939968974091574, 1.2221265187030803]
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
    then: {c_h_urgency: Low}
  - if: {d_h_m: Medium, v_x_mps: Positive}
    then: {c_h_urgency: Low}
  - if: {d_h_m: High, v_x_mps: Negative}
    then: {c_h_urgency: High}
  - if: {d_h_m: High, v_x_mps: Zero}
    then: {c_h_urgency: Low}
  - if: {d_h_m: High, v_x_mps: Positive}
    then: {c_h_urgency: High}
- name: C2
  description: 'vertical dominance: already apart vertically and not closing'
  inputs:
  - name: abs_d_v_m
    universe: [0, 300]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [0, 20.783255567725227, 85.96558024964128, 143.9238258523597]
    - name: Medium
      type: triangle
      params: [98.5012733503319, 181.5644091115117, 210.36308647074168]
    - name: High
      type: trapezoid
      params: [216.40456626046597, 226.22462681881962, 250.21366878274046, 334.1208719067767]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.725260548490123, -7.755870801068495, -7.364398716042816, -1.4853958746342015]
    - name: Zero
      type: triangle
      params: [-4.47340209043001, 0.340374837642608, 1.1993228158185976]
    - name: Positive
      type: trapezoid
      params: [0, 4.046815115793629, 8.612192089222596, 11.173863856418457]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.04016639070627654, 0.09879706014412436, 0.45936115152464346, 0.4863681137375163]
    - name: Medium
      type: triangle
      params: [0.26602795835555976, 0.6235346230647764, 0.7362178988279272]
    - name: High
      type: trapezoid
      params: [0.5575617452403974, 0.656194065972953, 0.9759430548645825, 1.0643624197916968]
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
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {c_v_dominance: Medium}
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
      params: [-0.10136612223985912, -0.04736414757627168, 0.33009430061701583, 0.5241708938015965]
    - name: Medium
      type: triangle
      params: [0.3795709433550287, 0.5771975419189953, 0.9059707628540046]
    - name: High
      type: trapezoid
      params: [0.5192380998295791, 0.7231732522249344, 0.8360163119479419, 1.363111610798329]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0.11225380969707041, 0.17750389251763465, 0.3369670703366307, 0.4538368311910377]
    - name: Medium
      type: triangle
      params: [0.3306301608716219, 0.4447943255851093, 0.7696327925127583]
    - name: High
      type: trapezoid
      params: [0.5267960865174482, 0.7075268395548887, 0.8022870408568809, 0.8629799618235918]
  outputs:
  - name: w_h
    universe: [0, 0.3]
    default: 0.15
    terms:
    - name: Low
      type: trapezoid
      params: [-0.03205109160071309, 0.002672450841156082, 0.05055045425612033, 0.11034761696167057]
    - name: Medium
      type: triangle
      params: [0.08705696630806568, 0.1583860065725311, 0.32866125721158385]
    - name: High
      type: trapezoid
      params: [0.15, 0.23398672176464436, 0.29288384339212725, 0.31118858560294693]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {c_h_urgency: Low, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Low, c_v_dominance: Medium}
    then: {w_h: Low}
  - if: {c_h_urgency: Low, c_v_dominance: High}
    then: {w_h: Low}
  - if: {c_h_urgency: Medium, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: Low}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: Low}
