# Label map of the adapter rostests (vision_msgs_adapter.test, jsk_adapters.test,
# autoware_adapters.test): labels 1 and 2 (car and person) tracked, 5 (bus) known but ignored.
labels:
  "1": car
  "2": pedestrian
  "5": ignore
  car: car
  person: pedestrian
  bus: ignore
