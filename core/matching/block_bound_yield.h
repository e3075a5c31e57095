// Whether the ranking's block bound (distance_bound.h) is worth asking of the models it matches
// at once (ranking.cpp). Each model the bound cannot exclude is then matched anyway, so the bound
// pays only for those it spares: in a cluster of near copies it spares almost none (block means
// tell them apart no better than their summaries) and costs about what their matches do. Once it
// spares fewer than one in kWorthIfSparesOneIn of a batch's models, the next batch asks it of
// about one model in kSampledOneIn only, chosen by a hash of the model's position so that the
// sample does not keep to one source of a fill whose copies are interleaved; the others are
// matched without it. The sample keeps measuring it: a thread whose sample sees it sparing more
// asks it of every model again at once, and so does the next batch (as the ranking leaves a
// cluster, or as the k-th best tightens on a rigid-weighted collection, whose first batches are
// judged against a loose one). Skipping a bound never changes the answer, only the work.
#pragma once

#include <cstddef>
#include <cstdint>

namespace reebdex {

class BlockBoundYield {
 public:
  static constexpr std::uint32_t kSampledOneIn = 8;
  static constexpr std::size_t kWorthIfSparesOneIn = 4;
  static constexpr std::size_t kJudgedFrom = 64;        // a batch's bounds: fewer tell too little
  static constexpr std::size_t kJudgedFromSamples = 8;  // within a thread's share

  // Whether the model at `position` is in the sample.
  static bool sampled(int position) {
    return (std::uint32_t(position) * 2654435761u) >> 29 == 0;  // Knuth's multiplicative hash
  }

  // One thread's share of a batch.
  class Part {
   public:
    explicit Part(bool sampling) : sampling_(sampling) {}
    bool asks(int position) const { return !sampling_ || sampled(position); }
    // After a model it asked: whether the bound spared it.
    void saw(bool spared) {
      if (!sampling_) return;
      ++samples_;
      spares_ += spared;
      if (samples_ >= kJudgedFromSamples && spares_ * kWorthIfSparesOneIn >= samples_)
        sampling_ = false;
    }
    bool sampling() const { return sampling_; }

   private:
    bool sampling_;
    std::size_t samples_ = 0, spares_ = 0;
  };

  Part part() const { return Part(sampling_); }
  // After a batch: the models it bounded, and how many of them the bound spared.
  void record(std::size_t bounded, std::size_t spared) {
    if (bounded >= kJudgedFrom) sampling_ = spared * kWorthIfSparesOneIn < bounded;
  }
  bool sampling() const { return sampling_; }

 private:
  bool sampling_ = false;
};

}  // namespace reebdex
