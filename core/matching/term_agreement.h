// How much of a collection each kind of term sees, without labels (docs/matching.md, Ranking a
// collection by its own terms). Two independent intrinsic terms (the charts and the spectrum)
// agree on a model's nearest neighbours when the collection's classes are isometric (poses of a
// character); two independent rigid ones (the panoramic views and D2) agree when its classes
// differ by rigid shape (an asset library's chairs and tables). The kind whose terms agree more
// is given the larger share of the fused distance.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/matching/chart_set.h"
#include "core/matching/distance_options.h"

namespace reebdex {

struct TermAgreement {
  // The mean share of each model's kAgreementNeighbours nearest neighbours that both terms of a
  // kind name, over the sample: 0 (never the same) to 1 (always).
  double intrinsic = 0, extrinsic = 0;
  std::size_t models = 0;  // the sampled models that have every term
};

constexpr std::size_t kAgreementSample = 256;  // models measured at most (a stride sample)
constexpr int kAgreementNeighbours = 5;
// Below this many sampled models the neighbourhoods say nothing: the agreement counts as even.
constexpr std::size_t kAgreementMinimum = 4 * kAgreementNeighbours;

// The positions of the models measured in a collection of `models`: all of them, or
// kAgreementSample spread evenly over it.
std::vector<std::size_t> agreement_sample(std::size_t models);

// The agreement over `sample` (models without a spectrum, panoramic views or D2 are left out),
// the charts compared under `charts`' chart options and the spectra in its spectral_form.
// O(sample²) distances on `threads` threads.
TermAgreement term_agreement(std::span<const ChartSet* const> sample,
                             const ModelDistanceOptions& charts, int threads = 0);

// The rigid term's share under ranking `auto`: kMaxRigidWeight · σ((extrinsic − intrinsic) /
// kAgreementScale), so that a collection whose rigid terms clearly agree more is ranked mostly
// by its rigid shape and the other way round; an even agreement (or too few models) gives half
// of kMaxRigidWeight. The intrinsic terms always keep a tenth at least.
constexpr double kMaxRigidWeight = 0.9;
constexpr double kAgreementScale = 0.02;
double automatic_rigid_weight(const TermAgreement& agreement);

}  // namespace reebdex
