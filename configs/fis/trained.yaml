format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: release21-wide.yaml
  seed: 1
  generations: 40
  selected_generation: 25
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
  fitness: {name: normalised, start: 9.539405, best: 9.445705}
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
    generation: 25
    encounters: 150
    nmac: 21
    nmac_without: 150
    risk_ratio: 0.14
    induced_nmac: 0
    collisions: 23
    median_extra_path_pct: 2.2487049386776743
    fitness: 6.127944012382328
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
      params: [-182.0062982831179, -133.73155555064645, -18.56177681272097, -10.445363210279153]
    - name: Ahead
      type: triangle
      params: [-8.552802212187512, 11.495794137973474, 21.077467691773997]
    - name: Right
      type: trapezoid
      params: [42.21295992097082, 77.93664285695449, 88.9898860398201, 251.93142571474107]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-213.87815905675131, -123.43741114052676, -74.9500287724745, -24.781249131215628]
    - name: Zero
      type: triangle
      params: [-136.33553813021456, 121.05499617810547, 121.05499617810547]
    - name: Positive
      type: trapezoid
      params: [-58.58064120906832, 67.9475732032513, 174.21642752888718, 216.32913944778872]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.0140076253673642, -0.7620227156762254, -0.7105148058533169, -0.07520713331492143]
    - name: Zero
      type: triangle
      params: [-0.42002217251324425, 0, 0.6120083245300921]
    - name: Right
      type: trapezoid
      params: [0.01999508702059929, 0.315828498589887, 1.2556909303554245, 1.2880386755065898]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {bearing_deg: Left, rel_heading_deg: Negative}
    then: {a_geom_sense: Zero}
  - if: {bearing_deg: Left, rel_heading_deg: Zero}
    then: {a_geom_sense: Zero}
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
      params: [-252.47612626646156, -166.41904478729003, -102.23629095936009, 0.8447539202985406]
    - name: Zero
      type: triangle
      params: [-38.995629028121556, 19.194586500425736, 75.77598495837805]
    - name: Positive
      type: trapezoid
      params: [-15.06605496624916, 143.11201851051675, 186.6791771855813, 222.1670215729347]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-199.27084631434883, 105.24788924404379, 250.76913075830868, 662.9992553335244]
    - name: Medium
      type: triangle
      params: [313.42227220155473, 638.6354091716704, 951.4862111030933]
    - name: High
      type: trapezoid
      params: [479.14437472774296, 818.1907621844925, 991.9430147856197, 1044.0397120533148]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.09970964070691715, 0.04794085517452784, 0.32249906321641825, 0.36807870509131674]
    - name: Medium
      type: triangle
      params: [0.3986348194585083, 0.4314361157115278, 0.784768589547046]
    - name: High
      type: trapezoid
      params: [0.3577520552022319, 0.6570950794808877, 0.9561949944138655, 1.0385074985314016]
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
    then: {a_threat: Medium}
- name: A5
  description: geometry decides the sense; with none, turn the way the target lies
  inputs:
  - name: a_geom_sense
    universe: [-1, 1]
    terms:
    - name: Left
      type: trapezoid
      params: [-1.216044903849641, -0.9711344157666434, -0.733161463902252, 0]
    - name: Zero
      type: triangle
      params: [-0.3678399058851557, 0.4075411791791348, 0.6503795858537529]
    - name: Right
      type: trapezoid
      params: [0.2181876538922933, 0.6287653953154919, 0.7918339781996927, 0.9941231102969075]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-206.31563674226274, -180, -99.52364043723459, 19.89392497454074]
    - name: Zero
      type: triangle
      params: [-63.442338245512666, 3.91802430737254, 95.06055317963126]
    - name: Positive
      type: trapezoid
      params: [-90.31747094994651, 39.23806597540741, 155.23573117051666, 180.20464839147212]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.1937736396193577, -0.9189527915346073, -0.4504165303647211, 0.08549054301185818]
    - name: Zero
      type: triangle
      params: [-0.4688289366335454, 0.04608640077628906, 0.763971347869621]
    - name: Right
      type: trapezoid
      params: [-0.28811072874448185, 0.7071298982014143, 1.076045296426724, 1.1115755983330105]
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
      params: [-1.0319574344408444, -1.0319574344408444, -0.5821510947276874, -0.20958675825855477]
    - name: Zero
      type: triangle
      params: [-0.7094368849824895, -0.03236718388530582, 0.20984905891682912]
    - name: Right
      type: trapezoid
      params: [0.040558877920836664, 0.448125014361606, 0.6032963110110429, 1.0109100493396472]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [83.18680278849101, 83.18680278849101, 250.2303916360982, 736.7218145414695]
    - name: Medium
      type: triangle
      params: [183.54126514174953, 598.7535334102336, 697.2292369545435]
    - name: High
      type: trapezoid
      params: [600, 1063.3372077735391, 1122.5690586844428, 1218.2695953121759]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-91.17133509297652, -90.19744327448383, -64.2222097871431, 3.4244518433203854]
    - name: Zero
      type: triangle
      params: [-50.35014617689477, 5.560309411864652, 61.10691262413753]
    - name: Right
      type: trapezoid
      params: [0, 69.29580775561033, 88.54919720455383, 111.52930641059413]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_sense: Left, d_h_m: Low}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Left, d_h_m: Medium}
    then: {dpsi_ca_deg: Zero}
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
      params: [-0.03294758362715293, 0.11490559539060458, 0.285508236542212, 0.5334402350161027]
    - name: Medium
      type: triangle
      params: [0.18544235784175656, 0.3750945323269588, 0.6720107873646566]
    - name: High
      type: trapezoid
      params: [0.34595921532956464, 0.75, 0.9290539019090581, 1.1912333592105415]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-62.230961014076065, -61.67654144009694, -26.612211501366456, -12.849319387992884]
    - name: Zero
      type: triangle
      params: [-30.483433258159224, -8.246904802839804, 20]
    - name: Positive
      type: trapezoid
      params: [-1.53660636276856, 0.34024485991370024, 46.86915850931095, 52.899305967274614]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-11.266571382585877, -9.386305242984013, -3.3762519984813535, 1.081031285188058]
    - name: Zero
      type: triangle
      params: [-5.398946068567266, 0.08461954098706362, 5.196370552133246]
    - name: Increase
      type: trapezoid
      params: [0.5028609534069389, 2.38247156445562, 8.867743322587888, 9.641153611935515]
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
      params: [-353.62860731804415, -300.47365163667456, -6.698434849602108, 114.34395882747236]
    - name: Level
      type: triangle
      params: [-202.95952500568896, 23.859781522407307, 168.61876867226394]
    - name: Below
      type: trapezoid
      params: [33.318159319510876, 53.49832776257382, 298.3409705066264, 298.3409705066264]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-204.71625031062115, -194.89019541798586, -50, 7.059312521112135]
    - name: Zero
      type: triangle
      params: [-122.0087903635268, -56.12296176373437, 20.09033522245206]
    - name: Positive
      type: trapezoid
      params: [9.06426655682598, 89.83092367235994, 183.6792255219952, 232.92695848546657]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.1796389402460852, -1.088511998166403, -0.48167443535888843, -0.0896376553995629]
    - name: Zero
      type: triangle
      params: [-0.4910356984309887, 0.17233012783343166, 0.5332547896401708]
    - name: Climb
      type: trapezoid
      params: [-0.10101995973673449, 0.47463996254285107, 0.5924316152903937, 0.872279678020951]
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
    then: {b_sense: Descend}
- name: B2
  description: vertical threat from separation and vertical closure
  inputs:
  - name: abs_d_v_m
    universe: [0, 300]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-20.352832972800545, 27.442983783165694, 59.01054505140607, 197.2351537266257]
    - name: Medium
      type: triangle
      params: [57.497386585230956, 170.41639900865238, 203.4855221941604]
    - name: High
      type: trapezoid
      params: [146.75309091734727, 207.94873328481575, 261.7866445662414, 313.58066897591976]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-12.526008995574738, -10.851494337666011, -1.120966382374917, -0.9630577603658868]
    - name: Zero
      type: triangle
      params: [-1.455164423703281, -1.2296945359457507, 1.8974645283783935]
    - name: Positive
      type: trapezoid
      params: [1.7411888641478726, 2.4671499247486564, 9.498195070826188, 16.171944556346737]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0.10599962280302307, 0.10599962280302307, 0.16714108724857354, 0.5]
    - name: Medium
      type: triangle
      params: [0.25, 0.4364202001146999, 0.8093369095063307]
    - name: High
      type: trapezoid
      params: [0.42788193789746487, 0.6658981757761075, 1.0171741123783207, 1.1403756635150302]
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
      params: [-1.397730318947304, -1.0705609349567144, -0.37843955582984545, -0.15700994453387312]
    - name: Zero
      type: triangle
      params: [-0.5992898644776802, -0.22333939498576985, 0.4545400584105134]
    - name: Climb
      type: trapezoid
      params: [0.22933683251390907, 0.3169607545941151, 0.6714905891804888, 0.8192888183791238]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.03479881460213158, 0.0431631470186721, 0.294627364077918, 0.5631648979034724]
    - name: Medium
      type: triangle
      params: [0.2900909115262186, 0.5248556537870317, 0.5768395641657291]
    - name: High
      type: trapezoid
      params: [0.31722894844700994, 0.7561760284026395, 0.8860150101395944, 1.141926350286404]
  outputs:
  - name: dh_ca_m
    universe: [-450, 450]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-469.78594563171646, -445.1796630181849, -224.0075793106616, -21.196044197018473]
    - name: Zero
      type: triangle
      params: [-182.48986449137593, 149.0992983349952, 423.90652094312594]
    - name: Up
      type: trapezoid
      params: [104.8931363170483, 232.8066768579708, 464.6708656534106, 496.52900379422215]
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
      params: [-0.14311958226225138, 0.08692067515874824, 0.2789661896541487, 0.5293322955634603]
    - name: Medium
      type: triangle
      params: [0.036945909601208846, 0.6926661796460097, 0.75]
    - name: High
      type: trapezoid
      params: [0.5324356952629795, 0.7644441647014847, 1.0217266574073887, 1.1019661992180343]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-13.727318571798564, -9.951904351299039, -4.61509177436659, -0.6083323227853616]
    - name: Zero
      type: triangle
      params: [-5.765220318058031, 3.8208493710540736, 4.29878897237939]
    - name: Positive
      type: trapezoid
      params: [1.4512593379357228, 3.787756822827482, 10.888933493176637, 14.566476970232715]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-3.790920885395081, -2.766959507660583, -1.5186803112779115, 0.020509454393154936]
    - name: Zero
      type: triangle
      params: [-1.9379199781037424, 0.034704013630935726, 3.598085356528023]
    - name: Increase
      type: trapezoid
      params: [0.7634411946608805, 3.5878913763202123, 5.2929777512829626, 5.935061079385144]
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
      params: [-386.4233888175517, 0.5875615548907653, 531.9397465324382, 609.2817839355814]
    - name: Medium
      type: triangle
      params: [334.5605737539562, 1053.3891085298878, 1057.6794638264407]
    - name: High
      type: trapezoid
      params: [637.8018282521396, 691.4648456848039, 1100.3535458688223, 1297.377280639586]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-74.7389700602954, -70.4617107037638, -19.074031821531904, 42.36640131626985]
    - name: Zero
      type: triangle
      params: [5.3078385375421675, 5.838040097795885, 55.643948016205954]
    - name: Positive
      type: trapezoid
      params: [-2.770568133039708, 23.30781484327823, 60, 67.59882955958929]
  outputs:
  - name: c_h_urgency
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.04701358430399434, 0.10357013932937022, 0.16980282174293404, 0.6489829346209677]
    - name: Medium
      type: triangle
      params: [0.2638968360015306, 0.5562823155515227, 0.75]
    - name: High
      type: trapezoid
      params: [0.5553247748995087, 0.6654938812441193, 0.9135889696235537, 1.1904749996355044]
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
      params: [0, 24.938292097802833, 95.43961241302841, 143.9238258523597]
    - name: Medium
      type: triangle
      params: [58.678067194059025, 150, 210.36308647074168]
    - name: High
      type: trapezoid
      params: [203.01592297829978, 225, 250.21366878274046, 384.00106733440447]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-9.65858447589113, -8.635979984730069, -7.229098440556401, -0.23867719123012432]
    - name: Zero
      type: triangle
      params: [-4.47340209043001, -1.9178608767897467, 1.7402016258217485]
    - name: Positive
      type: trapezoid
      params: [0.530902551788865, 2.506772427613844, 8.612192089222596, 13.014595328274911]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.31572859214891597, 0.11298079733294215, 0.48090167429114594, 0.48238577254742393]
    - name: Medium
      type: triangle
      params: [0.301955792469201, 0.6235346230647764, 0.7568013256536774]
    - name: High
      type: trapezoid
      params: [0.5467709885653571, 0.700907245126154, 0.920704237333671, 1.0356435578765872]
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
    then: {c_v_dominance: High}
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
      params: [-0.05893853217514306, -0.04736414757627168, 0.4131623885906442, 0.5066160444835249]
    - name: Medium
      type: triangle
      params: [0.25289811345783914, 0.5067528459829994, 0.8620154548848133]
    - name: High
      type: trapezoid
      params: [0.27300007746811816, 0.75, 0.886970372392231, 1.2528137819187148]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.006442496547337619, 0.1270786747060017, 0.21544592587941622, 0.4538368311910377]
    - name: Medium
      type: triangle
      params: [0.35714485701858006, 0.45319551002554975, 0.7521304148667013]
    - name: High
      type: trapezoid
      params: [0.4859722496738809, 0.6076618833534703, 0.7151134684494604, 0.8956647281077428]
  outputs:
  - name: w_h
    universe: [0, 0.3]
    default: 0.15
    terms:
    - name: Low
      type: trapezoid
      params: [-0.03205109160071309, 0.027629282328894535, 0.06148790443773294, 0.14954319756877624]
    - name: Medium
      type: triangle
      params: [0.08938300952607425, 0.16179609650474497, 0.2747443404815444]
    - name: High
      type: trapezoid
      params: [0.15, 0.23398672176464436, 0.30850055727535436, 0.33615641320822376]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {c_h_urgency: Low, c_v_dominance: Low}
    then: {w_h: Medium}
  - if: {c_h_urgency: Low, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: Low, c_v_dominance: High}
    then: {w_h: Medium}
  - if: {c_h_urgency: Medium, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: Low}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: Medium}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: Medium}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: Low}
