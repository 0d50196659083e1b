# Label map of the adapter rostests (vision_msgs_adapter.test, jsk_adapters.test): labels 1 and
# 2 tracked, 5 known but ignored.
labels:
  "1": car
  "2": pedestrian
  "5": ignore
