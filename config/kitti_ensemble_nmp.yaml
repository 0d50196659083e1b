# The KITTI ensemble (models/kitti_ensemble.pt: five seeds of kitti.pt's recipe, their scores
# averaged), with kitti.pt's tracking rules. Chosen by cross-validation over kitti_train
# (docs/benchmarks.md, twenty-third round). Its five networks run stacked, in one pass: on a GPU
# with CUDA graphs it costs about what kitti.pt does (1.04 against 0.93 ms per frame on an H100),
# on one CPU core 3.5x, so kitti.pt stays the default.
extends: kitti_nmp.yaml

model_path: ../models/kitti_ensemble.pt
