// The daemon's Prometheus metrics (text exposition format 0.0.4):
//   reebdex_requests_total{route,status}            counter
//   reebdex_request_duration_seconds{route}         histogram
//   reebdex_errors_total{code}                      counter, every error answered, by code
//   reebdex_signature_seconds                       histogram, one mesh's read + clean + analysis
//   reebdex_analyses_stopped_total{reason}          counter, analyses cut short: timeout, cancelled
//   reebdex_models{collection}, reebdex_charts{collection}, reebdex_collections   gauges (snapshot)
//   reebdex_ready                                   gauge, 1 once the index is loaded
//   reebdex_searches_running, reebdex_searches_waiting   gauges (catalog/search_admission.h)
// `route` is the route's template (api/route_table.h), "unmatched" for anything else, so that
// label values stay few whatever clients send.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "storage/model_index.h"

namespace reebdex {

class Histogram {
 public:
  explicit Histogram(std::vector<double> upper_bounds);
  void observe(double value);
  // Lines `NAME_bucket{LABELS,le="..."} n`, `NAME_sum{LABELS}`, `NAME_count{LABELS}`.
  void render(std::string& out, std::string_view name, std::string_view labels) const;

 private:
  std::vector<double> bounds_;
  std::vector<std::uint64_t> counts_;  // per bucket, not cumulative
  double sum_ = 0;
  std::uint64_t count_ = 0;
};

// The searches holding a place and waiting for one, when the metrics are read.
struct SearchLoad {
  int running = 0, waiting = 0;
};

class Metrics {
 public:
  void record_request(std::string_view route, int status, double seconds);
  void record_error(std::string_view code);
  void record_signature(double seconds);
  // An analysis cut short: by its time limit ("timeout") or because its client had gone
  // ("cancelled").
  void record_analysis_stopped(std::string_view reason);
  std::string prometheus(const IndexSnapshot& snapshot, bool ready, SearchLoad searches = {}) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, int>, std::uint64_t> requests_;
  std::map<std::string, Histogram> durations_;
  std::map<std::string, std::uint64_t> errors_;
  std::map<std::string, std::uint64_t> stopped_analyses_{{"cancelled", 0}, {"timeout", 0}};
  Histogram signature_seconds_{{0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10, 30}};
};

// A Prometheus label value with \, " and newlines escaped.
std::string prometheus_label_value(std::string_view value);

}  // namespace reebdex
