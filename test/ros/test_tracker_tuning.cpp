// The dynamic_reconfigure ranges (cfg/TrackerTuning.cfg) are the tracker's own (the config
// loader and Tracker::retune use the same constants), so a value the server accepts is one the
// tracker accepts, and the YAML's value always fits the server.
#include <gtest/gtest.h>

#include <tuple>

#include "../../nodelets/messages.h"  // the generated TrackerTuningConfig
#include "ogr3mot/tracker.h"

TEST(TrackerTuning, ReconfigureRangesAreTheTrackersRanges) {
  const ogr3mot::TrackerTuningConfig low = ogr3mot::TrackerTuningConfig::__getMin__();
  const ogr3mot::TrackerTuningConfig high = ogr3mot::TrackerTuningConfig::__getMax__();
  for (const auto& [name, cfg_low, cfg_high] :
       {std::tuple{"node_threshold", low.node_threshold, high.node_threshold},
        std::tuple{"edge_threshold", low.edge_threshold, high.edge_threshold},
        std::tuple{"min_score", low.min_score, high.min_score}}) {
    EXPECT_DOUBLE_EQ(cfg_low, ogr3mot::kThresholdRange.low) << name;
    EXPECT_DOUBLE_EQ(cfg_high, ogr3mot::kThresholdRange.high) << name;
  }
  EXPECT_DOUBLE_EQ(low.max_time_since_update, ogr3mot::kMaxTimeSinceUpdateRange.low);
  EXPECT_DOUBLE_EQ(high.max_time_since_update, ogr3mot::kMaxTimeSinceUpdateRange.high);
}
