// What ranking keeps of a shape: its charts' types, attributes and signatures, split by type
// because disks are only ever matched with disks and annuli with annuli, and the logarithms of its
// Laplace-Beltrami spectrum. Compact (one chart is 192 bytes, the spectrum 80) so that a
// million models stay in memory.
#pragma once

#include <array>
#include <memory_resource>
#include <span>
#include <vector>

#include "core/matching/chart_samples.h"
#include "core/signatures/shape_signature.h"

namespace reebdex {

// Means of the log signature over blocks of consecutive samples: the cheap lower bound of a
// chart distance that pruned ranking starts from (core/matching/distance_bound.h).
constexpr int kSignatureBlocks = 8;
using SignatureBlocks = std::array<float, kSignatureBlocks>;

struct ChartDescriptor {
  int chart_id = 0;  // id in the shape's own chart list, for reporting matches
  float area_ratio = 0;
  float f_span_ratio = 0;
  // The 64 samples as the chart metric compares them (SampleScale), in 16-bit steps: one copy per
  // chart, since a resident collection holds millions; in log scale, log(max(lambda, 1e-3)) is
  // computed once, so ranking calls no log.
  ChartSamples samples{};
  SignatureBlocks blocks{};  // block means of samples, computed with them (the ranking bound's)
  // The Reeb graph arc the chart is the preimage of (node ids of its shape's graph): two charts
  // sharing a node touch, which partial matching's sub-graph constraint reads. -1: not known (a
  // model stored before nodes were).
  int lower_node = -1, upper_node = -1;
  // Over a cut's cap (ReebChart::over_cut): only a partial search's query has such charts.
  bool over_cut = false;
};

// Whether two charts of one shape touch: their arcs share a Reeb graph node.
bool charts_touch(const ChartDescriptor& a, const ChartDescriptor& b);

// How a descriptor keeps its samples: lambda itself (the paper's metric) or its logarithm
// (the default metric). A query is compared only with models of the same scale.
enum class SampleScale { linear, log };

// Vanishing charts (a band between saddles at tied levels) have lambda near 0; the floor keeps
// their logarithm finite and treats every lambda below it as the same.
constexpr float kLogSignatureFloor = 1e-3f;

// A chart's descriptor: attributes narrowed to float, samples in `scale`, their blocks.
ChartDescriptor chart_descriptor(int chart_id, double area_ratio, double f_span_ratio,
                                 const Signature& signature, SampleScale scale = SampleScale::log);

// Its vectors take their memory from a resource: the heap by default, and for a loaded
// collection a file-backed arena that keeps the charts out of anonymous memory (storage/
// chart_arena.h, docs/storage.md). A set copy-constructed is on the heap and one moved keeps its
// memory, but one assigned keeps the memory of the set it replaces (std::pmr does not propagate
// on assignment): place a set with placed_in, construct it, never assign it.
struct ChartSet {
  std::pmr::vector<ChartDescriptor> disks;  // those around minima of f (feature points) first
  std::pmr::vector<ChartDescriptor> annuli;
  std::size_t minimum_disks = 0;  // disks[0, minimum_disks) hold a minimum, the rest a maximum
  // log_spectrum() of the shape's eigenvalues; empty for a model analysed without (collections
  // made before the spectrum, whose ranking is by charts alone).
  std::pmr::vector<float> log_spectrum{};
  // panoramic_descriptor() of the shape (the rigid term) and its D2 histogram (a second rigid
  // view that only term_agreement reads); empty for a model indexed before the rigid term.
  std::pmr::vector<float> rigid{};
  std::pmr::vector<float> d2{};

  std::size_t size() const { return disks.size() + annuli.size(); }
};

// A copy of `set` whose vectors are allocated from `resource`, exactly as large as they need.
ChartSet placed_in(const ChartSet& set, std::pmr::memory_resource* resource);

// Which part of a ChartSet a chart goes to.
enum class ChartGroup { minimum_disk, maximum_disk, annulus };

struct GroupedChart {
  ChartGroup group;
  ChartDescriptor descriptor;
};

// The one builder of ChartSets, for queries and stored models alike: disks at minima, then disks
// at maxima, then annuli, each group in the order given.
ChartSet chart_set(std::span<const GroupedChart> charts);
// A disk whose lower node is a minimum of f holds a feature point: a minimum disk.
ChartGroup chart_group(const ShapeSignature& shape, const ReebChart& chart);
ChartSet chart_set(const ShapeSignature& shape, SampleScale scale = SampleScale::log);
// The shape's charts and its spectrum's eigenvalues (MeshAnalysis::spectrum), as ranking keeps
// them.
ChartSet chart_set(const ShapeSignature& shape, const std::vector<double>& eigenvalues,
                   SampleScale scale = SampleScale::log);

}  // namespace reebdex
