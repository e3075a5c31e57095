// A Reeb chart as the charts table keeps it: what ranking needs (type, which end of f a disk
// holds, attributes, samples) plus what listings show (perimeters, face count), and the way
// back from stored rows to the ChartSet that core's one builder makes.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/matching/chart_set.h"
#include "core/signatures/shape_signature.h"

namespace reebdex {

struct StoredChart {
  int chart_index = 0;  // position in the shape's chart list
  int chart_id = 0;
  ChartType type = ChartType::disk;
  bool at_minimum = false;  // a disk whose lower node is a minimum of f (a feature point)
  double area_ratio = 0;
  double f_span_ratio = 0;
  std::optional<double> perimeter_short, perimeter_long;  // a disk has one boundary
  int face_count = 0;
  Signature samples{};
  // The chart's arc of the Reeb graph (node ids), which partial matching reads; none for models
  // stored before schema version 7 (until a reindex).
  std::optional<int> lower_node, upper_node;
};

// The shape's charts in their own order, chart_index = position.
std::vector<StoredChart> stored_charts(const ShapeSignature& shape);

// The ChartSet chart_set(shape) gives, bit for bit, from stored_charts(shape) in chart_index
// order: each chart's group and descriptor passed to core's one ChartSet builder; with the
// stored eigenvalues, the log spectrum chart_set(shape, eigenvalues) gives; samples in `scale`
// (the collection's metric's).
ChartSet chart_set_from_stored(std::span<const StoredChart> charts,
                               const std::vector<double>& eigenvalues = {},
                               SampleScale scale = SampleScale::log);

}  // namespace reebdex
