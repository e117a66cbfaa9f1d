format: fisra-fis/1
name: paper-manual-trained
description: 'The paper''s hand-set 3D FIS-RA tree (§2.6): FIS-A horizontal, FIS-B vertical, FIS-C weights.'
provenance:
  kind: trained
  started_from: release21-wide.yaml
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
    alone_weight: 1.0
    override_weight: 1.0
    batch: 32
  fitness: {name: normalised, start: 9.875234, best: 9.742459}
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
    generation: 40
    encounters: 150
    nmac: 21
    nmac_without: 150
    risk_ratio: 0.14
    induced_nmac: 0
    collisions: 24
    median_extra_path_pct: 2.7983062739045024
    fitness: 6.435960842798892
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
      params: [-133.81234785978117, -100.15612280210348, -18.56177681272097, 54.492085205130685]
    - name: Ahead
      type: triangle
      params: [-3.20880719924335, -3.20880719924335, 26.18566482263873]
    - name: Right
      type: trapezoid
      params: [42.21295992097082, 60, 140.74449001052102, 257.8711157062151]
  - name: rel_heading_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-179.08561660895973, -116.90446718555633, -55.84894475721313, -42.71223379000473]
    - name: Zero
      type: triangle
      params: [-122.95841403451456, 103.90763621686085, 108.71746397027967]
    - name: Positive
      type: trapezoid
      params: [-64.8592912449002, 51.72299792735362, 149.33852590388028, 187.87628431213832]
  outputs:
  - name: a_geom_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-0.9210651902206795, -0.8034683759189317, -0.7620227156762254, -0.0039788436299363905]
    - name: Zero
      type: triangle
      params: [-0.397530087392467, 0.0029508451873729866, 0.5703251577448374]
    - name: Right
      type: trapezoid
      params: [-0.0005665181012987374, 0.6180869575779704, 1.11069042653493, 1.3955749185522592]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {bearing_deg: Left, rel_heading_deg: Negative}
    then: {a_geom_sense: Left}
  - if: {bearing_deg: Left, rel_heading_deg: Zero}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Left, rel_heading_deg: Positive}
    then: {a_geom_sense: Right}
  - if: {bearing_deg: Ahead, rel_heading_deg: Negative}
    then: {a_geom_sense: Left}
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
      params: [-252.47612626646156, -166.41904478729003, -68.79274627098457, 23.244126719442825]
    - name: Zero
      type: triangle
      params: [-124.93673069346278, 25.40318073850104, 59.42613583325487]
    - name: Positive
      type: trapezoid
      params: [10.696372703014237, 143.11201851051675, 168.90203435556816, 222.1670215729347]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-156.4124291899555, 23.373219598093186, 146.3197488604518, 814.1852664718837]
    - name: Medium
      type: triangle
      params: [362.6673810972229, 673.8523489925129, 992.231760641391]
    - name: High
      type: trapezoid
      params: [612.7303784842579, 888.766802550212, 991.9430147856197, 1044.0397120533148]
  outputs:
  - name: a_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.27737005449566, 0.12163429066645454, 0.32249906321641825, 0.5589851272333]
    - name: Medium
      type: triangle
      params: [0.3435469026384115, 0.4687065982819063, 0.7174406790597256]
    - name: High
      type: trapezoid
      params: [0.1964180125912834, 0.6570950794808877, 0.9565367932592262, 1.1410985361489454]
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
    then: {a_threat: High}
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
      params: [-1.1876970619670566, -0.9152939862644016, -0.48418351353490063, -0.17318155695592846]
    - name: Zero
      type: triangle
      params: [-0.3678399058851557, 0.49828104784695204, 0.5268274363426884]
    - name: Right
      type: trapezoid
      params: [0.33052511012810704, 0.790486586577837, 0.8984569166831056, 1.0230613752048934]
  - name: desired_turn_deg
    universe: [-180, 180]
    unit: deg
    terms:
    - name: Negative
      type: trapezoid
      params: [-225.32581449234286, -143.59245878192516, -116.33203715143054, 18.5437871512296]
    - name: Zero
      type: triangle
      params: [-51.51086238044266, 27.932188625964017, 102.70465831834339]
    - name: Positive
      type: trapezoid
      params: [-117.12105829561455, 39.23806597540741, 169.711087878937, 200.05503291961645]
  outputs:
  - name: a_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-1.0031571960940802, -0.9727288125740354, -0.5329291471052104, 0.11537388546364945]
    - name: Zero
      type: triangle
      params: [-0.38305774101516976, 0.2130416525936922, 1.0307948105212488]
    - name: Right
      type: trapezoid
      params: [-0.2851276847534361, 0.7071298982014143, 1, 1.0244181211562493]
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
    then: {a_sense: Right}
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
      params: [-1.0319574344408444, -0.9460096096421925, -0.4193771317936549, -0.1061077413972277]
    - name: Zero
      type: triangle
      params: [-0.7094368849824895, -0.03236718388530582, 0.3590196154996639]
    - name: Right
      type: trapezoid
      params: [0.040558877920836664, 0.5643302387830988, 0.6032963110110429, 0.889985791661123]
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [146.44656749406982, 146.44656749406982, 296.81132866321144, 736.7218145414695]
    - name: Medium
      type: triangle
      params: [327.6025698139665, 702.501217834261, 765.427030054831]
    - name: High
      type: trapezoid
      params: [600, 1093.185338870515, 1105.2066461053341, 1216.783119903981]
  outputs:
  - name: dpsi_ca_deg
    universe: [-90, 90]
    unit: deg
    default: 0
    terms:
    - name: Left
      type: trapezoid
      params: [-92.95751500049582, -86.28654432411318, -64.2222097871431, -7.749528391064997]
    - name: Zero
      type: triangle
      params: [-53.11291221972345, -2.7468165714754904, 49.843053794940566]
    - name: Right
      type: trapezoid
      params: [12.84170445464267, 71.59741378837634, 82.65419203194526, 107.79507041927731]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {a_sense: Left, d_h_m: Low}
    then: {dpsi_ca_deg: Left}
  - if: {a_sense: Left, d_h_m: Medium}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Left, d_h_m: High}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Zero, d_h_m: Low}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Zero, d_h_m: Medium}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Zero, d_h_m: High}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: Low}
    then: {dpsi_ca_deg: Zero}
  - if: {a_sense: Right, d_h_m: Medium}
    then: {dpsi_ca_deg: Right}
  - if: {a_sense: Right, d_h_m: High}
    then: {dpsi_ca_deg: Zero}
- name: A4
  description: slow the closure when the threat is high and closing
  inputs:
  - name: a_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.06569951354431373, 0.2175727112836146, 0.3964668932082045, 0.45465133395265633]
    - name: Medium
      type: triangle
      params: [0.25, 0.3750945323269588, 0.7954532821682359]
    - name: High
      type: trapezoid
      params: [0.3788729784020349, 0.75, 0.986087816305118, 1.0444294407695243]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-76.00603621908857, -66.64946143710806, -20.961234078496005, -4.221429880525376]
    - name: Zero
      type: triangle
      params: [-17.866191004848247, -1.567679114077396, 20]
    - name: Positive
      type: trapezoid
      params: [-28.69732527752561, -5.838748673095018, 44.236390830719856, 46.86915850931095]
  outputs:
  - name: dvx_ca_mps
    universe: [-10, 10]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-13.171590189498634, -9.535291562437205, -2.369310941729659, -0.3833628500294278]
    - name: Zero
      type: triangle
      params: [-6.930655192124627, 0.08461954098706362, 6.330266853787395]
    - name: Increase
      type: trapezoid
      params: [0.5028609534069389, 4.680518491221725, 8.35609948878147, 12.066774131000766]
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
      params: [-373.2584277116449, -230.2325597458173, 106.76105726140206, 113.0159733256438]
    - name: Level
      type: triangle
      params: [-237.0171942622595, 0, 152.69312627279461]
    - name: Below
      type: trapezoid
      params: [33.318159319510876, 66.28396849292227, 286.06229701471426, 298.3409705066264]
  - name: dh_target_m
    universe: [-200, 200]
    unit: m
    terms:
    - name: Negative
      type: trapezoid
      params: [-250.92530817265927, -186.07751470735582, -50, 8.401675303347204]
    - name: Zero
      type: triangle
      params: [-100.1889815225208, -46.888395227037066, 57.42222790439245]
    - name: Positive
      type: trapezoid
      params: [50, 58.35810017843396, 179.60774121630837, 284.2415650855686]
  outputs:
  - name: b_sense
    universe: [-1, 1]
    default: 0
    terms:
    - name: Descend
      type: trapezoid
      params: [-1.133031955285971, -1.133031955285971, -0.47411938051594776, -0.0896376553995629]
    - name: Zero
      type: triangle
      params: [-0.6674101905902834, 0.32383967227472166, 0.6764253667888602]
    - name: Climb
      type: trapezoid
      params: [-0.354458886224393, 0.48855682434499137, 0.872279678020951, 0.9905273471798359]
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
      params: [-25.92232819096926, 15.445054772153053, 15.445054772153053, 175.5239281773132]
    - name: Medium
      type: triangle
      params: [57.497386585230956, 194.6239426414011, 232.67560113958498]
    - name: High
      type: trapezoid
      params: [171.3590784603884, 214.39184495123123, 279.0737169161569, 318.56919816917787]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-12.526008995574738, -10.703981189964203, -5.38340772695179, -0.8193658908178763]
    - name: Zero
      type: triangle
      params: [-4.303792998429656, 0.16336976810307346, 1.1703022762688815]
    - name: Positive
      type: trapezoid
      params: [1.455442955255077, 5.684565430440733, 9.498195070826188, 16.171944556346737]
  outputs:
  - name: b_threat
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [0.020093797167158416, 0.10599962280302307, 0.2716959193557722, 0.5]
    - name: Medium
      type: triangle
      params: [0.18554899172037964, 0.43683043420451373, 0.8585030044785124]
    - name: High
      type: trapezoid
      params: [0.49450859308988615, 0.7026629117743312, 0.9742799339770164, 1.0821553568229347]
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
    then: {b_threat: Low}
  - if: {abs_d_v_m: Medium, v_z_mps: Positive}
    then: {b_threat: High}
  - if: {abs_d_v_m: High, v_z_mps: Negative}
    then: {b_threat: Medium}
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
      params: [-1.2828972507726915, -1.1793778077543025, -0.37843955582984545, -0.22685497197688573]
    - name: Zero
      type: triangle
      params: [-0.6480527018997911, -0.03754561811715096, 0.4545400584105134]
    - name: Climb
      type: trapezoid
      params: [0.24830234190836709, 0.31763736441744855, 0.6714905891804888, 0.959986953465584]
  - name: b_threat
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [-0.03479881460213158, 0.05022785888816647, 0.24433480396660623, 0.5906218498396621]
    - name: Medium
      type: triangle
      params: [0.28423275589249436, 0.5257766921151122, 0.5257766921151122]
    - name: High
      type: trapezoid
      params: [0.24125691110798222, 0.7303041409849746, 0.7561760284026395, 1.1737743064834678]
  outputs:
  - name: dh_ca_m
    universe: [-450, 450]
    unit: m
    default: 0
    terms:
    - name: Down
      type: trapezoid
      params: [-450.0526375684324, -442.7072438025503, -421.38076932785805, -21.196044197018473]
    - name: Zero
      type: triangle
      params: [-369.33524651793175, 149.0992983349952, 495.9320053193767]
    - name: Up
      type: trapezoid
      params: [145.27189633370602, 251.0100014907, 488.8566378532221, 498.851199257217]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {b_sense: Descend, b_threat: Low}
    then: {dh_ca_m: Down}
  - if: {b_sense: Descend, b_threat: Medium}
    then: {dh_ca_m: Down}
  - if: {b_sense: Descend, b_threat: High}
    then: {dh_ca_m: Down}
  - if: {b_sense: Zero, b_threat: Low}
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: Medium}
    then: {dh_ca_m: Up}
  - if: {b_sense: Zero, b_threat: High}
    then: {dh_ca_m: Up}
  - if: {b_sense: Climb, b_threat: Low}
    then: {dh_ca_m: Down}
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
      params: [-0.23967632518342316, 0.05567477287414649, 0.31679389041947426, 0.46382035185055814]
    - name: Medium
      type: triangle
      params: [0.01277407076748066, 0.5966963275165268, 0.7794922795747078]
    - name: High
      type: trapezoid
      params: [0.5654981198679813, 0.8670349691017328, 1.0224280074401388, 1.0688174656996605]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-12.176232350655004, -12.176232350655004, -4.085084558347884, -0.6197152756365932]
    - name: Zero
      type: triangle
      params: [-5.422228412009896, 3.8208493710540736, 3.8208493710540736]
    - name: Positive
      type: trapezoid
      params: [-0.024960149146764886, 2.018350585645398, 10.888933493176637, 13.892916615157194]
  outputs:
  - name: dvz_ca_mps
    universe: [-5, 5]
    unit: m/s
    default: 0
    terms:
    - name: Decrease
      type: trapezoid
      params: [-3.1078892533234397, -2.7693543156124214, -1.2068380992739438, -0.33877285923965056]
    - name: Zero
      type: triangle
      params: [-1.8235565313483866, -0.7984574867316989, 3.246066011506349]
    - name: Increase
      type: trapezoid
      params: [1.358183351799568, 3.5329352401134826, 4.315125743199287, 5.935061079385144]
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
    then: {dvz_ca_mps: Zero}
- name: C1
  description: 'horizontal urgency: close and closing'
  inputs:
  - name: d_h_m
    universe: [0, 1200]
    unit: m
    terms:
    - name: Low
      type: trapezoid
      params: [-145.80324361142812, 16.1479680313546, 434.398438357543, 512.8729286945751]
    - name: Medium
      type: triangle
      params: [271.10268481503033, 791.1543128423922, 874.8668432504601]
    - name: High
      type: trapezoid
      params: [637.8018282521396, 735.9118150954542, 1220.6051494225878, 1315.0439111508263]
  - name: v_x_mps
    universe: [-60, 60]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-70.4617107037638, -68.58118080099297, -22.33222670172747, 55.22553974333726]
    - name: Zero
      type: triangle
      params: [8.79857471634571, 16.338217675424733, 45.10337063121044]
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
      params: [-0.25266667767655715, 0.1302188383184475, 0.14385784485952874, 0.6140382082311538]
    - name: Medium
      type: triangle
      params: [0.2638968360015306, 0.5562823155515227, 0.75]
    - name: High
      type: trapezoid
      params: [0.4955573957458357, 0.5925951998409363, 0.8305571645928508, 1.3114074740332902]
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
      params: [-0.2661285698182496, 20.783255567725227, 85.96558024964128, 143.9238258523597]
    - name: Medium
      type: triangle
      params: [98.5012733503319, 180.55233352752222, 210.36308647074168]
    - name: High
      type: trapezoid
      params: [216.40456626046597, 230.6656700116055, 250.21366878274046, 340.94050852299347]
  - name: v_z_mps
    universe: [-10, 10]
    unit: m/s
    terms:
    - name: Negative
      type: trapezoid
      params: [-10.725260548490123, -9.57494075943062, -7.79382826658885, -4.5276372255475685]
    - name: Zero
      type: triangle
      params: [-3.595835753991616, -1.384105609254358, 0.004338125042897323]
    - name: Positive
      type: trapezoid
      params: [0.3303563445005547, 2.686686751921144, 8.612192089222596, 11.632801808512932]
  outputs:
  - name: c_v_dominance
    universe: [0, 1]
    default: 0
    terms:
    - name: Low
      type: trapezoid
      params: [-0.06101069921579047, 0.11617094989629868, 0.37548979599327104, 0.5430421056984915]
    - name: Medium
      type: triangle
      params: [0.26602795835555976, 0.6087230142631161, 0.7362178988279272]
    - name: High
      type: trapezoid
      params: [0.6294071223546531, 0.663199539744613, 0.920704237333671, 0.9818902739990159]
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
    then: {c_v_dominance: High}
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
      params: [-0.10136612223985912, 0.0038567870471515157, 0.33009430061701583, 0.5531052282410717]
    - name: Medium
      type: triangle
      params: [0.3521768406903395, 0.6807235692144042, 0.8409045619131089]
    - name: High
      type: trapezoid
      params: [0.5192380998295791, 0.7628918155030796, 0.886970372392231, 1.4545655923232694]
  - name: c_v_dominance
    universe: [0, 1]
    terms:
    - name: Low
      type: trapezoid
      params: [0.037901687840144735, 0.14837768012868152, 0.3369670703366307, 0.5219122926854204]
    - name: Medium
      type: triangle
      params: [0.3685134786816446, 0.4231343632678986, 0.6733669015384578]
    - name: High
      type: trapezoid
      params: [0.4859722496738809, 0.5429977053646629, 0.8040810798557694, 0.8629799618235918]
  outputs:
  - name: w_h
    universe: [0, 0.3]
    default: 0.15
    terms:
    - name: Low
      type: trapezoid
      params: [0.0073044444141929996, 0.01652333997616553, 0.057331983867298014, 0.14954319756877624]
    - name: Medium
      type: triangle
      params: [0.08705696630806568, 0.14610090096884717, 0.29537103492303335]
    - name: High
      type: trapezoid
      params: [0.17989297299389043, 0.2551595996488768, 0.30850055727535436, 0.31118858560294693]
  operators: {and: min, or: max, implication: min, aggregation: max}
  defuzzification: {method: centroid, resolution: 101}
  rules:
  - if: {c_h_urgency: Low, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Low, c_v_dominance: Medium}
    then: {w_h: Low}
  - if: {c_h_urgency: Low, c_v_dominance: High}
    then: {w_h: Medium}
  - if: {c_h_urgency: Medium, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: Medium, c_v_dominance: Medium}
    then: {w_h: Medium}
  - if: {c_h_urgency: Medium, c_v_dominance: High}
    then: {w_h: Low}
  - if: {c_h_urgency: High, c_v_dominance: Low}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: Medium}
    then: {w_h: High}
  - if: {c_h_urgency: High, c_v_dominance: High}
    then: {w_h: High}
