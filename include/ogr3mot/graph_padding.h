#pragma once

#include <array>
#include <cstddef>

#include "ogr3mot/tracking_graph.h"

namespace ogr3mot {

// Rows per model input kind of a padded graph: detection nodes, track nodes, detection edges,
// track edges. A CUDA graph is captured once per bucket and replayed for every graph that fits.
using GraphBuckets = std::array<std::size_t, 4>;

// One size for every kind: the smallest power of two (at least `smallest`) that holds each kind's
// rows and its padding row. A replay takes about as long for any size, so one size for all kinds
// costs nothing and leaves a stream only a few buckets: few enough to capture them all at load.
// scripts/ogr3mot_tools/padding.py applies the same rule (test/python/test_padding.py).
GraphBuckets bucketsFor(const TrackingGraph& graph, std::size_t smallest = 16);

// Writes the graph's eight model inputs grown to `buckets` into `padded`; its other arrays are
// left empty. Padded feature rows are zero and every padded edge joins the padding detection (row
// N_D) or the padding track node (row N_T) only, so no real node reads a padded row and the real
// rows' scores are those of the unpadded graph. Reuses `padded`'s capacity. Throws
// std::invalid_argument when the graph does not fit the buckets.
void padGraph(const TrackingGraph& graph, const GraphBuckets& buckets, TrackingGraph& padded);

}  // namespace ogr3mot
