# jsk_recognition_msgs/BoundingBox labels -> tracked classes, for the JskBoxesAdapterNodelet
# (docs/ros.md). Shipped for detectors that number KITTI's classes from 1 (Car, Pedestrian,
# Cyclist). Copy it for your detector: every label it reports must be listed, as one of car,
# pedestrian, bicycle, motorcycle, bus, trailer, truck, or as ignore.
labels:
  "1": car
  "2": pedestrian
  "3": bicycle
