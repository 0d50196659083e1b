Lane[] lanes
