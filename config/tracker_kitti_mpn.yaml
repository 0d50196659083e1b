# The MPN baseline (paper Sec. 4.2) on KITTI: no track nodes or track edges in the graph; a track
# is the sequence of its matched detections (updater.matching: mpn). Train its model on graphs
# made with this file (scripts/train.py --config config/tracker_kitti_mpn.yaml).
extends: tracker_kitti.yaml

updater:
  matching: mpn
