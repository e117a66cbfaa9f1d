format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: release21-wide.yaml
  seed: 1
  generations: 40
  selected_generation: 5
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
  fitness: {name: normalised, start: 8.639009, best: 8.618531}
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
    generation: 5
    encounters: 150
    nmac: 21
    nmac_without: 150
    risk_ratio: 0.14
    induced_nmac: 0
    collisions: 23
    median_extra_path_pct: 2.4752803828908263
    fitness: 5.269614200776683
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
      params: [-139.91888530497835, -95.97103008027985, -18.56177681272097, -10.445363210279153]
    - name: Ahead
      type: triangle
      params: [-3.20880719924335, -3.20880719924335, 26.18566482263873]
    - name: Right
      type: trapezoid
      params: [42.21295992097082, 60, 140.74449001052102, 251.93142571474107]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-174.93355289124565, -126.47066938575085, -90, -15.416441075517286]
    - name: Zero
      type: triangle
      params: [-136.33553813021456, 108.71746397027967, 121.05499617810547]
    - name: Positive
      type: trapezoid
      params: [-58.58064120906832, 67.9475732032513, 149.33852590388028, 212.1773268266304]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-0.9210651902206795, -0.8034683759189317, -0.5, -0.0039788436299363905]
    - name: Zero
      type: triangle
      params: [-0.3125995441850704, 0, 0.6418069815966823]
    - name: Right
      type: trapezoid
      params: [-0.024111624925891233, 0.315828498589887, 1.11069042653493, 1.1556414707208256]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {bearing_deg: Left, rel_heading_deg: Negative}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Left, rel_heading_deg: Zero}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Left, rel_heading_deg: Positive}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Ahead, rel_heading_deg: Negative}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Ahead, rel_heading_deg: Zero}
    then: {a_geom_sense: Right}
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
      params: [-244.99705108584013, -166.41904478729003, -102.23629095936009, 0.34508595308814805]
    - name: Zero
      type: triangle
      params: [-90, -20.457718732119982, 51.79947237820429]
    - name: Positive
      type: trapezoid
      params: [-29.821619342218465, 143.11201851051675, 168.90203435556816, 222.1670215729347]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-132.4524011124223, 23.373219598093186, 209.5815887079002, 696.3796931942153]
    - name: Medium
      type: triangle
      params: [370.6556038236088, 652.0468530109355, 951.4862111030933]
    - name: High
      type: trapezoid
      params: [612.7303784842579, 818.1907621844925, 991.9430147856197, 1044.0397120533148]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.11237770614063045, 0.04794085517452784, 0.35419059797969127, 0.5]
    - name: Medium
      type: triangle
      params: [0.3435469026384115, 0.4687065982819063, 0.75]
    - name: High
      type: trapezoid
      params: [0.2353999175509155, 0.6570950794808877, 0.9561949944138655, 1.1622297950076026]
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
    then: {a_threat: Low}
- name: A5
  description: geometry decides the sense; with none, turn the way the target lies
  inputs:
  - name: a_geom_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1.2256629986265957, -0.9711344157666434, -0.5489665186255996, 0]
    - name: Zero
      type: triangle
      params: [-0.3678399058851557, 0.4075411791791348, 0.6503795858537529]
    - name: Right
      type: trapezoid
      params: [0.17183250739804015, 0.6287653953154919, 0.8863961267668163, 1.0230613752048934]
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
      params: [-136.1317050551449, 39.23806597540741, 160.24217285651093, 180.20464839147212]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1, -0.9727288125740354, -0.4504165303647211, 0.08549054301185818]
    - name: Zero
      type: triangle
      params: [-0.4688289366335454, 0, 0.763971347869621]
    - name: Right
      type: trapezoid
      params: [0.0025918495541890803, 0.7071298982014143, 1, 1.0244181211562493]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_geom_sense: Left, desired_turn_deg: Negative}
    then: {a_sense: Right}
  - if: {a_geom_sense: Left, desired_turn_deg: Zero}
    then: {a_sense: Left}
  - if: {a_geom_sense: Left, desired_turn_deg: Positive}
    then: {a_sense: Zero}
  - if: {a_geom_sense: Zero, desired_turn_deg: Negative}
    then: {a_sense: Left}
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
      params: [-1.0319574344408444, -0.9646094157989057, -0.5682844511317287, -0.0550617169304949]
    - name: Zero
      type: triangle
      params: [-0.7094368849824895, -0.03236718388530582, 0.28415152789241904]
    - name: Right
      type: trapezoid
      params: [0.040558877920836664, 0.448125014361606, 0.6032963110110429, 1]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [83.18680278849101, 146.44656749406982, 246.88958762064794, 797.9301011283478]
    - name: Medium
      type: triangle
      params: [242.9409205043111, 750.8216990005003, 765.427030054831]
    - name: High
      type: trapezoid
      params: [600, 1073.1911343261804, 1192.3774904935399, 1218.2695953121759]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-90.19744327448383, -90.19744327448383, -64.2222097871431, 0]
    - name: Zero
      type: triangle
      params: [-50.35014617689477, 5.560309411864652, 61.10691262413753]
    - name: Right
      type: trapezoid
      params: [11.931269246197978, 55.204080833623856, 82.65419203194526, 100.76465320529707]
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
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Zero, d_h_m: High}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: Low}
    then: {dpsi_ca_deg: Zero}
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
      params: [-0.03294758362715293, 0.16643111765606242, 0.3723922014504457, 0.5334402350161027]
    - name: Medium
      type: triangle
      params: [0.25, 0.3750945323269588, 0.7954532821682359]
    - name: High
      type: trapezoid
      params: [0.3987289741982838, 0.75, 1, 1.0444294407695243]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-75.78544233765496, -72.96777487751609, -20.961234078496005, -12.849319387992884]
    - name: Zero
      type: triangle
      params: [-24.88389679675633, 3.50063892797499, 20]
    - name: Positive
      type: trapezoid
      params: [-5.853768493639962, 1.5463431748837602, 41.96123323943217, 46.86915850931095]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-11.266571382585877, -11.266571382585877, -3.2739841128076423, -0.3833628500294278]
    - name: Zero
      type: triangle
      params: [-4.641051152454248, 0.08461954098706362, 5.196370552133246]
    - name: Increase
      type: trapezoid
      params: [0.5028609534069389, 5, 8.867743322587888, 9.641153611935515]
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
      params: [-353.62860731804415, -300, 74.86338012271563, 119.00333926310529]
    - name: Level
      type: triangle
      params: [-237.0171942622595, 6.278848911284858, 124.40777771322166]
    - name: Below
      type: trapezoid
      params: [33.318159319510876, 66.28396849292227, 298.3409705066264, 303.23362969423465]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-254.19414910558922, -204.71625031062115, -50, 8.401675303347204]
    - name: Zero
      type: triangle
      params: [-95.7586027478338, -46.888395227037066, 20.09033522245206]
    - name: Positive
      type: trapezoid
      params: [50, 50, 195.39295099057833, 232.92695848546657]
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
      params: [-0.6674101905902834, 0.32383967227472166, 0.6764253667888602]
    - name: Climb
      type: trapezoid
      params: [-0.354458886224393, 0.4432113355602039, 0.872279678020951, 0.9905273471798359]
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
      params: [-20.352832972800545, -8.14862510150861, 15.798752791168706, 175.5239281773132]
    - name: Medium
      type: triangle
      params: [33.22866046348561, 170.41639900865238, 232.67560113958498]
    - name: High
      type: trapezoid
      params: [146.75309091734727, 207.94873328481575, 261.7866445662414, 318.56919816917787]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-12.526008995574738, -11.59257849872641, -2.8912396105134133, -0.9630577603658868]
    - name: Zero
      type: triangle
      params: [-4.1509859033853775, 0.6696827384225095, 1.1703022762688815]
    - name: Positive
      type: trapezoid
      params: [1.455442955255077, 2.4671499247486564, 9.498195070826188, 16.171944556346737]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0.06267193413619113, 0.10599962280302307, 0.25, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.5, 0.8464388428645615]
    - name: High
      type: trapezoid
      params: [0.4180051570080322, 0.6956865767031242, 1.0171741123783207, 1.1243559143636401]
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
    then: {b_threat: Medium}
- name: B3
  description: 'altitude change: the sense, scaled by the threat'
  inputs:
  - name: b_sense
    universe: [-1, 1]
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.1549371060387794, -1.152104097678876, -0.37843955582984545, -0.22685497197688573]
    - name: Zero
      type: triangle
      params: [-0.6707215675979559, -0.03754561811715096, 0.4545400584105134]
    - name: Climb
      type: trapezoid
      params: [0.22933683251390907, 0.31763736441744855, 0.6714905891804888, 0.8054676196106451]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.03479881460213158, 0.05022785888816647, 0.19385618205249716, 0.5906218498396621]
    - name: Medium
      type: triangle
      params: [0.2900909115262186, 0.5248556537870317, 0.5768395641657291]
    - name: High
      type: trapezoid
      params: [0.3389457629740624, 0.7561760284026395, 0.7561760284026395, 1.1225946671063691]
  outputs:
  - name: dh_ca_m
    universe: [-450, 450]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-445.1796630181849, -445.1796630181849, -309.0542014903404, -21.196044197018473]
    - name: Zero
      type: triangle
      params: [-225, 149.0992983349952, 417.8278929712146]
    - name: Up
      type: trapezoid
      params: [104.8931363170483, 207.65579365059085, 464.6708656534106, 496.52900379422215]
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
      params: [-0.14311958226225138, 0.0319905560088408, 0.31679389041947426, 0.5437126269045808]
    - name: Medium
      type: triangle
      params: [0.03757774364715149, 0.5615181172885371, 0.75]
    - name: High
      type: trapezoid
      params: [0.5663841247108929, 0.75, 1.0217266574073887, 1.0688174656996605]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-12.176232350655004, -9.951904351299039, -4.61509177436659, -0.6197152756365932]
    - name: Zero
      type: triangle
      params: [-5.422228412009896, 3.8208493710540736, 3.8208493710540736]
    - name: Positive
      type: trapezoid
      params: [-0.024960149146764886, 2.018350585645398, 10.888933493176637, 14.566476970232715]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-3.132035596866003, -3.1078892533234397, -1.2068380992739438, 0.30501347364981773]
    - name: Zero
      type: triangle
      params: [-1.6749806581046802, -0.38554565994244366, 3.246066011506349]
    - name: Increase
      type: trapezoid
      params: [1.6172453502625932, 3.5329352401134826, 5.389459406311369, 5.935061079385144]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_threat: Low, v_z_mps: Negative}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: Low, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Low, v_z_mps: Positive}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: Medium, v_z_mps: Negative}
    then: {dvz_ca_mps: Decrease}
  - if: {b_threat: Medium, v_z_mps: Zero}
    then: {dvz_ca_mps: Zero}
  - if: {b_threat: Medium, v_z_mps: Positive}
    then: {dvz_ca_mps: Increase}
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
      params: [-156.6953723756497, 0.5875615548907653, 531.9397465324382, 600]
    - name: Medium
      type: triangle
      params: [334.5605737539562, 791.1543128423922, 874.8668432504601]
    - name: High
      type: trapezoid
      params: [637.8018282521396, 818.6948000390109, 1220.6051494225878, 1315.0439111508263]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-70.4617107037638, -68.58118080099297, -19.074031821531904, 31.598242531234742]
    - name: Zero
      type: triangle
      params: [8.79857471634571, 10.330278164617644, 45.10337063121044]
    - name: Positive
      type: trapezoid
      params: [0, 23.30781484327823, 57.25727895071319, 60]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.16210078471922432, 0.07928377442426315, 0.16980282174293404, 0.6140382082311538]
    - name: Medium
      type: triangle
      params: [0.2638968360015306, 0.5562823155515227, 0.75]
    - name: High
      type: trapezoid
      params: [0.5553247748995087, 0.6605331016501764, 0.8305571645928508, 1.1904749996355044]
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
      params: [0, 25.327341231686287, 85.96558024964128, 143.9238258523597]
    - name: Medium
      type: triangle
      params: [98.5012733503319, 150, 210.36308647074168]
    - name: High
      type: trapezoid
      params: [204.54863153631283, 225, 250.21366878274046, 340.94050852299347]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.414845483863013, -9.57494075943062, -7.364398716042816, -0.49929438542512433]
    - name: Zero
      type: triangle
      params: [-4.47340209043001, 0.340374837642608, 1.7402016258217485]
    - name: Positive
      type: trapezoid
      params: [1.5657701608150478, 3.9953775696861418, 8.612192089222596, 11.173863856418457]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.07640267043392315, 0.11298079733294215, 0.42268325149881847, 0.4863681137375163]
    - name: Medium
      type: triangle
      params: [0.26602795835555976, 0.6235346230647764, 0.7362178988279272]
    - name: High
      type: trapezoid
      params: [0.5467709885653571, 0.700907245126154, 0.920704237333671, 1.0839548865000255]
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
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {c_v_dominance: High}
  - if: {abs_d_v_m: High, v_z_mps: Zero}
    then: {c_v_dominance: Medium}
  - if: {abs_d_v_m: High, v_z_mps: Positive}
    then: {c_v_dominance: High}
- name: C3
  description: W_h, the horizontal weight; W_v = 1 - W_h
  inputs:
  - name: c_h_urgency
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.10165359637356383, -0.04736414757627168, 0.33009430061701583, 0.5897695717979524]
    - name: Medium
      type: triangle
      params: [0.25289811345783914, 0.5308146039771133, 0.8625327982787945]
    - name: High
      type: trapezoid
      params: [0.5192380998295791, 0.75, 0.8251936596407548, 1.3286603297920845]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0.037901687840144735, 0.11225380969707041, 0.23067481024845043, 0.4538368311910377]
    - name: Medium
      type: triangle
      params: [0.3306301608716219, 0.45319551002554975, 0.7521304148667013]
    - name: High
      type: trapezoid
      params: [0.4859722496738809, 0.6076618833534703, 0.8425505703727169, 0.8629799618235918]
  outputs:
  - name: w_h
    universe: [0, 0.3]
    default: 0.15
    terms:
    - name: Low
      type: trapezoid
      params: [-0.03205109160071309, 0.028169184328302833, 0.057331983867298014, 0.14954319756877624]
    - name: Medium
      type: triangle
      params: [0.08705696630806568, 0.1377072791244059, 0.2747443404815444]
    - name: High
      type: trapezoid
      params: [0.15, 0.23398672176464436, 0.30850055727535436, 0.31118858560294693]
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
    then: {w_h: Low}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: Low}
