# The KITTI ensemble (models/kitti_ensemble.pt: five seeds of kitti.pt's recipe, their scores
# averaged), with kitti.pt's tracking rules. Chosen by cross-validation over kitti_train
# (docs/benchmarks.md, twenty-third round); it costs five forward passes per frame, so it is
# the choice for a vehicle with the time to spare (a GPU, or the CPU at 10 Hz), not the default.
extends: kitti_nmp.yaml

model_path: ../models/kitti_ensemble.pt
