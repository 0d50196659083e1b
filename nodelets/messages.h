#pragma once

// Every generated message and dynamic_reconfigure header of this package, included first by
// every header of the ROS layer. The generated code lives in namespace ogr3mot and names
// `ros::...` unqualified, which would find ogr3mot::ros if that namespace were declared before
// these headers are read.
#include "ogr3mot/Detection3D.h"
#include "ogr3mot/Detection3DArray.h"
#include "ogr3mot/Track3D.h"
#include "ogr3mot/Track3DArray.h"
#include "ogr3mot/TrackerTuningConfig.h"  // dynamic_reconfigure (cfg/TrackerTuning.cfg)
