# autoware_msgs/DetectedObject labels -> tracked classes, for the AutowareObjectsAdapterNodelet
# (docs/ros.md). Shipped with the labels of Autoware.AI's detectors (car, person, bike, truck,
# bus, unknown) and common spellings of the same classes. Copy it for your detector: every label
# it reports must be listed, as one of car, pedestrian, bicycle, motorcycle, bus, trailer, truck,
# or as ignore; a label missing here is counted and logged with its text.
labels:
  car: car
  person: pedestrian
  pedestrian: pedestrian
  bike: bicycle
  bicycle: bicycle
  cyclist: bicycle
  motorbike: motorcycle
  motorcycle: motorcycle
  truck: truck
  bus: bus
  trailer: trailer
  unknown: ignore
