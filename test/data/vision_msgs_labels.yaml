# Label map of test/ros/vision_msgs_adapter.test: ids 1 and 2 tracked, 5 known but ignored.
labels:
  "1": car
  "2": pedestrian
  "5": ignore
