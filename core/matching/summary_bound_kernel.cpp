// summary_log_bounds on Highway's vectors, compiled once for each x86 target and chosen at run
// time for the machine (a build for Debian's baseline still runs AVX-512 where it is found).
// The same bound as summary_log_bounds_plain (summary_bound.cpp), lane by lane.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "core/matching/summary_bound_kernel.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// The include order matters: foreach_target first, then highway.
#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include "core/matching/summary_bound.h"

HWY_BEFORE_NAMESPACE();
namespace reebdex {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using Term = SummaryQuery::Term;
using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;
using D16 = hn::Rebind<hwy::float16_t, D>;

// The half floats of column c of a block, from `lane` on, as floats.
V load(D d, const SummaryColumns& columns, std::size_t block, std::size_t lane, int c) {
  return hn::PromoteTo(
      d, hn::LoadU(D16(), reinterpret_cast<const hwy::float16_t*>(columns.lanes(block, c) + lane)));
}

// Whether the half floats of column c from `lane` on are NaN, from their bits: targets without
// F16C promote a half NaN to a finite float (Highway 1.0's emulation).
hn::Mask<D> stored_nan(D d, const SummaryColumns& columns, std::size_t block, std::size_t lane,
                       int c) {
  const hn::Rebind<std::uint32_t, D> du32;
  const auto bits = hn::PromoteTo(
      du32, hn::LoadU(hn::Rebind<std::uint16_t, D>(), columns.lanes(block, c) + lane));
  const auto exponent = hn::Set(du32, 0x7c00), mantissa = hn::Set(du32, 0x03ff);
  return hn::RebindMask(d, hn::And(hn::Eq(hn::And(bits, exponent), exponent),
                                   hn::Ne(hn::And(bits, mantissa), hn::Zero(du32))));
}

// summary_error of stored values.
V error_of(D d, V stored) {
  return hn::MulAdd(hn::Abs(stored), hn::Set(d, 1.0f / 2048), hn::Set(d, 3e-8f));
}

// |x - stored|, less the stored value's rounding, at least 0.
V apart(D d, V x, V stored) {
  return hn::Max(hn::Zero(d), hn::Sub(hn::Abs(hn::Sub(x, stored)), error_of(d, stored)));
}

// A stored area less its rounding, at least 0.
V lower_area(D d, V stored) {
  return hn::Max(hn::Zero(d), hn::Sub(stored, error_of(d, stored)));
}

// A stored chart count's range of whole numbers (past 2048 a half float skips some).
V count_at_least(D d, V stored) {
  return hn::Ceil(hn::Sub(stored, error_of(d, stored)));
}
V count_at_most(D d, V stored) {
  return hn::Floor(hn::Add(stored, error_of(d, stored)));
}

// weight * log(x), and whether x is too small for a logarithm (the bound is then -infinity).
V weighted_log(D d, V x, float weight, hn::Mask<D>& nothing) {
  const V tiny = hn::Set(d, 1e-30f);
  nothing = hn::Or(nothing, hn::Not(hn::Gt(x, tiny)));  // NaN too
  return hn::Mul(hn::Set(d, weight), hn::Log(d, hn::Max(x, tiny)));
}

V spectral_bound(D d, const SummaryQuery& q, const SummaryColumns& columns, std::size_t block,
                 std::size_t lane, hn::Mask<D>& nothing) {
  using namespace summary_column;
  const V count = load(d, columns, block, lane, eigenvalue_count);
  V sum = hn::Zero(d);
  for (int e = 0; e < q.eigenvalues; ++e) {
    const V diff =
        apart(d, hn::Set(d, q.log_spectrum[e]), load(d, columns, block, lane, eigenvalues + e));
    const V term = q.spectral_l1 ? diff : hn::Mul(diff, diff);
    sum = hn::Add(sum, hn::IfThenElseZero(hn::Gt(count, hn::Set(d, float(e))), term));
  }
  nothing = hn::Or(nothing, hn::Eq(count, hn::Zero(d)));
  const V s = q.spectral_l1 ? sum : hn::Sqrt(sum);
  return hn::Mul(s, hn::Set(d, 1 - 1e-5f));
}

V rigid_bound(D d, const SummaryQuery& q, const SummaryColumns& columns, std::size_t block,
              std::size_t lane, hn::Mask<D>& nothing) {
  using namespace summary_column;
  V model[kSummaryRigidParts];
  for (int p = 0; p < kSummaryRigidParts; ++p) model[p] = load(d, columns, block, lane, rigid + p);
  nothing = hn::Or(nothing, stored_nan(d, columns, block, lane, rigid));
  V pair[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      V sum = hn::Zero(d);
      for (int t = 0; t < kCylinderParts; ++t)
        sum = hn::Add(sum, apart(d, hn::Set(d, q.rigid_parts[kCylinderParts * a + t]),
                                 model[kCylinderParts * b + t]));
      pair[a][b] = sum;
    }
  const auto sum3 = [](V x, V y, V z) { return hn::Add(hn::Add(x, y), z); };
  const V best = hn::Min(
      hn::Min(hn::Min(sum3(pair[0][0], pair[1][1], pair[2][2]),
                      sum3(pair[0][0], pair[1][2], pair[2][1])),
              hn::Min(sum3(pair[0][1], pair[1][0], pair[2][2]),
                      sum3(pair[0][1], pair[1][2], pair[2][0]))),
      hn::Min(sum3(pair[0][2], pair[1][0], pair[2][1]), sum3(pair[0][2], pair[1][1], pair[2][0])));
  // The pivots: the triangle inequality (pivot_bound of summary_bound.cpp).
  V by_pivots = best;
  for (int p = 0, pivots = shared_pivot_count(q, columns); p < pivots; ++p) {
    const V query = hn::Set(d, q.pivot_distances[p]);
    const V model = hn::PromoteTo(d, hn::LoadU(D16(), reinterpret_cast<const hwy::float16_t*>(
                                                          columns.pivot_lanes(block, p) + lane)));
    const V slack = hn::MulAdd(hn::Add(query, model), hn::Set(d, 1e-4f), error_of(d, model));
    by_pivots = hn::Max(by_pivots, hn::Sub(hn::Abs(hn::Sub(query, model)), slack));
  }
  return hn::Sub(hn::Mul(by_pivots, hn::Set(d, 1 - 1e-4f)), hn::Set(d, 2e-5f));
}

V charts_bound(D d, const SummaryQuery& q, const SummaryColumns& columns, std::size_t block,
               std::size_t lane) {
  using namespace summary_column;
  const auto at = [&](int c) { return load(d, columns, block, lane, c); };
  V sum = hn::Zero(d);
  const V zero = hn::Zero(d), half = hn::Set(d, 0.5f), shrink = hn::Set(d, 1 - 1e-4f);
  for (int g = 0; g < 2; ++g) {
    const int first = chart_group(g);
    const V smallest = lower_area(d, at(first + smallest_area)),
            count = count_at_least(d, at(first + chart_count));
    // The rest's range widened by its rounding.
    const V stored_lowest = at(first + rest_lowest_mean),
            stored_highest = at(first + rest_highest_mean);
    const V rest_lowest = hn::Sub(stored_lowest, error_of(d, stored_lowest)),
            rest_highest = hn::Add(stored_highest, error_of(d, stored_highest)),
            rest_area = lower_area(d, at(first + rest_smallest_area));
    V slot_means[kSummarySlots], slot_areas[kSummarySlots];
    for (int s = 0; s < kSummarySlots; ++s) {
      slot_means[s] = at(first + slot_mean + s);
      slot_areas[s] = lower_area(d, at(first + slot_area + s));
    }
    for (const SummaryQuery::Chart& c : q.groups[g]) {
      V pair = zero;
      if (q.chart_means) {
        const V mean = hn::Set(d, c.mean), area = hn::Set(d, c.area), margin = hn::Set(d, c.margin);
        const auto cost = [&](V gap, V model_area) {
          const V weight = !q.area_weighted ? hn::Set(d, 1.0f)
                           : q.containment  ? area
                                            : hn::Mul(half, hn::Add(area, model_area));
          return hn::Mul(weight, hn::Max(zero, hn::Sub(hn::Mul(gap, shrink), margin)));
        };
        pair = cost(hn::Max(hn::Max(hn::Sub(rest_lowest, mean), hn::Sub(mean, rest_highest)), zero),
                    rest_area);
        for (int s = 0; s < kSummarySlots; ++s)
          pair = hn::Min(pair, cost(apart(d, mean, slot_means[s]), slot_areas[s]));
      }
      sum = hn::Add(sum, hn::Min(pair, hn::Set(d, c.unmatched)));
    }
    const V surplus = hn::Max(zero, hn::Sub(count, hn::Set(d, float(q.groups[g].size()))));
    const V price = hn::Set(d, q.surplus_price);
    sum = hn::MulAdd(surplus, q.area_weighted ? hn::Mul(price, smallest) : price, sum);
  }
  if (q.normalise) {
    const V charts = hn::Max(hn::Set(d, q.query_charts),
                             hn::Add(count_at_most(d, at(chart_group(0) + chart_count)),
                                     count_at_most(d, at(chart_group(1) + chart_count))));
    sum = hn::IfThenElse(hn::Gt(charts, zero), sum / charts, sum);
  }
  return hn::Mul(sum, shrink);
}

void LogBounds(const SummaryQuery& q, const SummaryColumns& columns, float* out) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  const bool any = q.charts || q.spectrum == Term::bounded || q.rigid == Term::bounded;
  const V minus_infinity = hn::Set(d, -std::numeric_limits<float>::infinity());
  // A block is a whole number of vectors on every target, so every load stays inside it.
  for (std::size_t row = 0; row < columns.size(); row += lanes) {
    const std::size_t block = row / kSummaryLanes, lane = row % kSummaryLanes;
    hn::Mask<D> nothing = hn::FirstN(d, (!any || q.spectral_weight < 0) ? lanes : 0);
    V log_bound = hn::Zero(d);
    if (q.spectrum == Term::bounded)
      log_bound =
          hn::Add(log_bound, weighted_log(d, spectral_bound(d, q, columns, block, lane, nothing),
                                          q.spectral_weight, nothing));
    if (q.rigid == Term::bounded)
      log_bound =
          hn::Add(log_bound, weighted_log(d, rigid_bound(d, q, columns, block, lane, nothing),
                                          q.rigid_weight, nothing));
    if (q.charts)
      log_bound = hn::Add(log_bound, weighted_log(d, charts_bound(d, q, columns, block, lane),
                                                  q.charts_weight, nothing));
    const V margin = hn::MulAdd(hn::Abs(log_bound), hn::Set(d, 1e-6f), hn::Set(d, 1e-5f));
    const V bound = hn::IfThenElse(nothing, minus_infinity, hn::Sub(log_bound, margin));
    const std::size_t left = columns.size() - row;
    if (left >= lanes) {
      hn::StoreU(bound, d, out + row);
    } else {
      hn::BlendedStore(bound, hn::FirstN(d, left), d, out + row);
    }
  }
}

const char* TargetName() {
  return hwy::TargetName(HWY_TARGET);
}

}  // namespace HWY_NAMESPACE
}  // namespace reebdex
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace reebdex {

HWY_EXPORT(LogBounds);
HWY_EXPORT(TargetName);

void summary_log_bounds(const SummaryQuery& query, const SummaryColumns& columns,
                        std::span<float> out) {
  HWY_DYNAMIC_DISPATCH(LogBounds)(query, columns, out.data());
}

const char* summary_bound_target() {
  return HWY_DYNAMIC_DISPATCH(TargetName)();
}

}  // namespace reebdex
#endif
