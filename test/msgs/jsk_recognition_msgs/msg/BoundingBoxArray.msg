# A list of boxes.
Header header
BoundingBox[] boxes
