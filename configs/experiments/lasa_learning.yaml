# Paper B §V on the LASA handwriting data (issue 15, item 4): 5 demonstrations of one shape
# in, the 2 others held out. Every learner is a variant on the same recorded
# demonstrations; eval.trajectory compares its output with the held-out demonstrations
# (rmse_aligned: RMS point distance along the DTW path, metres).
#
#   perspecta ab configs/experiments/lasa_learning.yaml
#
# Variants:
#   hmm_keypoints                the paper's pipeline (LBG 128, Bakis HMM, key points, DTW, spline)
#   dtw_mean                     baseline: the mean of the demonstrations DTW-aligned to their medoid
#   gmr                          Gaussian mixture regression over the DTW phase (8 components)
#   promp                        the mean of a ProMP (20 basis functions) over the DTW phase
#   multimodal_gmr               modes clustered first, GMR per mode, each held-out demonstration
#                                scored against the mode that starts nearest it; learner.modes is
#                                the number of modes found (the table's "modes" column)
#   dtw_mean_from_start          the DTW mean moved to each held-out start, the offset fading
#                                linearly to 0 at the (common) end: the baseline of the next two
#   promp_from_start             one ProMP conditioned on each held-out demonstration's start
#   multimodal_promp_from_start  modes, a ProMP per mode, the nearest mode conditioned on the start
# The "from start" variants use the held-out start (where the robot is when it reproduces
# the task), nothing else of the held-out demonstrations; each held-out demonstration is
# scored against the reproduction from its own start (eval.trajectory pairing: in_order).
# The shapes are a sweep over the source's file: `perspecta ab` runs the graph once per shape
# (each shape's demonstrations recorded once and replayed into every variant;
# DIR/sweep/file=..._<Shape>.mat/, indexed by DIR/sweep.json). The variants' final
# evaluate.rmse_aligned per shape are the columns of the LASA table in docs/learning.md,
# multimodal_gmr's learner.modes its mode count:
#
#   perspecta ab configs/experiments/lasa_learning.yaml --out DIR
#   lasa_experiment --from-ab DIR          # the table with its summary rows into docs/learning.md
#
# The learners are deterministic.
perspecta: 1
description: LASA, all 20 shapes, 5 demonstrations in, 2 held out; the paper's HMM pipeline, the DTW mean, GMR, ProMP, multi-modal
seed: 1
nodes:
  demos:
    plugin: demos.lasa
    params: { file: "${PERSPECTA_DATA}/lasa-handwriting/GShape.mat", demonstrations: [0, 1, 2, 3, 4] }
  learner:
    plugin: learner.hmm_keypoints
    inputs: { demonstrations: demos.demonstrations }
  evaluate:
    plugin: eval.trajectory
    inputs: { trajectory: learner.generalised, reference: demos.held_out }
sweep:
  node: demos
  param: file
  values:
    - "${PERSPECTA_DATA}/lasa-handwriting/CShape.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/GShape.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/JShape.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/LShape.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Leaf_1.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Line.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Multi_Models_1.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Multi_Models_2.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Multi_Models_4.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/NShape.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/RShape.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Saeghe.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Sharpc.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Snake.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Spoon.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Sshape.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Trapezoid.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Worm.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/Zshape.mat"
    - "${PERSPECTA_DATA}/lasa-handwriting/heee.mat"
variants:
  hmm_keypoints: { learner: { plugin: learner.hmm_keypoints } }
  dtw_mean:      { learner: { plugin: learner.dtw_mean } }
  gmr:           { learner: { plugin: learner.gmr } }
  promp:         { learner: { plugin: learner.promp } }
  multimodal_gmr:
    learner: { plugin: learner.multimodal, params: { model: gmr } }
    evaluate: { inputs: { candidates: learner.modes } }
  dtw_mean_from_start:
    learner: { plugin: learner.multimodal, params: { model: dtw_mean, max_modes: 1, shift_to_start: true },
               inputs: { starts: demos.held_out } }
    evaluate: { inputs: { candidates: learner.reproductions }, params: { pairing: in_order } }
  promp_from_start:
    learner: { plugin: learner.multimodal, params: { model: promp, max_modes: 1, start_sigma: 0.0001 },
               inputs: { starts: demos.held_out } }
    evaluate: { inputs: { candidates: learner.reproductions }, params: { pairing: in_order } }
  multimodal_promp_from_start:
    learner: { plugin: learner.multimodal, params: { model: promp, start_sigma: 0.0001 },
               inputs: { starts: demos.held_out } }
    evaluate: { inputs: { candidates: learner.reproductions }, params: { pairing: in_order } }
