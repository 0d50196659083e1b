# vision_msgs/Detection3DArray hypothesis ids -> tracked classes, for the VisionMsgsAdapterNodelet
# (docs/ros.md). Shipped for OpenPCDet's KITTI models (class_names Car, Pedestrian, Cyclist,
# reported as 1, 2, 3). Copy it for your detector: every id it reports must be listed, as one of
# car, pedestrian, bicycle, motorcycle, bus, trailer, truck, or as ignore.
labels:
  "1": car
  "2": pedestrian
  "3": bicycle
