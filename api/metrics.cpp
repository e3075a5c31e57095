#include "api/metrics.h"

#include <cstdio>

#include "api/resident_memory.h"

namespace reebdex {
namespace {

const std::vector<double> kRequestBuckets = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05,
                                             0.1,    0.25,  0.5,    1,     2.5,  5,     10};

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

void header(std::string& out, std::string_view name, std::string_view type, std::string_view help) {
  out += "# HELP ";
  out += name;
  out += ' ';
  out += help;
  out += "\n# TYPE ";
  out += name;
  out += ' ';
  out += type;
  out += '\n';
}

}  // namespace

std::string prometheus_label_value(std::string_view value) {
  std::string out;
  for (char c : value) {
    if (c == '\\')
      out += "\\\\";
    else if (c == '"')
      out += "\\\"";
    else if (c == '\n')
      out += "\\n";
    else
      out += c;
  }
  return out;
}

Histogram::Histogram(std::vector<double> upper_bounds)
    : bounds_(std::move(upper_bounds)), counts_(bounds_.size() + 1, 0) {}

void Histogram::observe(double value) {
  std::size_t i = 0;
  while (i < bounds_.size() && value > bounds_[i]) ++i;
  ++counts_[i];
  sum_ += value;
  ++count_;
}

void Histogram::render(std::string& out, std::string_view name, std::string_view labels) const {
  std::uint64_t cumulative = 0;
  for (std::size_t i = 0; i <= bounds_.size(); ++i) {
    cumulative += counts_[i];
    out.append(name).append("_bucket{");
    if (!labels.empty()) out.append(labels).append(",");
    out.append("le=\"").append(i < bounds_.size() ? number(bounds_[i]) : "+Inf").append("\"} ");
    out.append(std::to_string(cumulative)).append("\n");
  }
  for (const char* suffix : {"_sum", "_count"}) {
    out.append(name).append(suffix);
    if (!labels.empty()) out.append("{").append(labels).append("}");
    out.append(" ").append(suffix[1] == 's' ? number(sum_) : std::to_string(count_)).append("\n");
  }
}

void Metrics::record_request(std::string_view route, int status, double seconds) {
  std::lock_guard lock(mutex_);
  ++requests_[{std::string(route), status}];
  auto it = durations_.find(std::string(route));
  if (it == durations_.end()) it = durations_.emplace(std::string(route), kRequestBuckets).first;
  it->second.observe(seconds);
}

void Metrics::record_error(std::string_view code) {
  std::lock_guard lock(mutex_);
  ++errors_[std::string(code)];
}

void Metrics::record_signature(double seconds) {
  std::lock_guard lock(mutex_);
  signature_seconds_.observe(seconds);
}

void Metrics::record_analysis_stopped(std::string_view reason) {
  std::lock_guard lock(mutex_);
  ++stopped_analyses_[std::string(reason)];
}

std::string Metrics::prometheus(const IndexSnapshot& snapshot, bool ready,
                                SearchLoad searches) const {
  std::string out;
  {
    std::lock_guard lock(mutex_);
    header(out, "reebdex_requests_total", "counter", "HTTP requests answered, by route and status");
    for (const auto& [key, n] : requests_)
      out += "reebdex_requests_total{route=\"" + prometheus_label_value(key.first) +
             "\",status=\"" + std::to_string(key.second) + "\"} " + std::to_string(n) + "\n";
    header(out, "reebdex_request_duration_seconds", "histogram",
           "time from the request's headers to its response, by route");
    for (const auto& [route, h] : durations_)
      h.render(out, "reebdex_request_duration_seconds",
               "route=\"" + prometheus_label_value(route) + "\"");
    header(out, "reebdex_errors_total", "counter", "error responses, by error code");
    for (const auto& [code, n] : errors_)
      out += "reebdex_errors_total{code=\"" + prometheus_label_value(code) + "\"} " +
             std::to_string(n) + "\n";
    header(out, "reebdex_signature_seconds", "histogram",
           "time to read, clean and analyse one uploaded mesh");
    signature_seconds_.render(out, "reebdex_signature_seconds", "");
    header(
        out, "reebdex_analyses_stopped_total", "counter",
        "analyses cut short, by reason: timeout (--max-analysis-seconds), cancelled (client gone)");
    for (const auto& [reason, n] : stopped_analyses_)
      out += "reebdex_analyses_stopped_total{reason=\"" + prometheus_label_value(reason) + "\"} " +
             std::to_string(n) + "\n";
  }
  header(out, "reebdex_ready", "gauge", "1 once the index is loaded and the daemon serves");
  out += std::string("reebdex_ready ") + (ready ? "1" : "0") + "\n";
  header(out, "reebdex_searches_running", "gauge", "searches holding a place (--max-searches)");
  out += "reebdex_searches_running " + std::to_string(searches.running) + "\n";
  header(out, "reebdex_searches_waiting", "gauge",
         "searches waiting for a place (at most --max-queued-searches)");
  out += "reebdex_searches_waiting " + std::to_string(searches.waiting) + "\n";
  header(out, "reebdex_collections", "gauge", "collections in the index");
  out += "reebdex_collections " + std::to_string(snapshot.collections.size()) + "\n";
  header(out, "reebdex_models", "gauge", "models in the in-memory snapshot, by collection");
  for (const auto& c : snapshot.collections)
    out += "reebdex_models{collection=\"" + prometheus_label_value(c->name) + "\"} " +
           std::to_string(c->models.size()) + "\n";
  header(out, "reebdex_damaged_models", "gauge",
         "stored models left out of ranking because their rows are damaged, by collection");
  for (const auto& c : snapshot.collections)
    out += "reebdex_damaged_models{collection=\"" + prometheus_label_value(c->name) + "\"} " +
           std::to_string(c->damage_count()) + "\n";
  header(out, "reebdex_charts", "gauge", "Reeb charts in the in-memory snapshot, by collection");
  for (const auto& c : snapshot.collections)
    out += "reebdex_charts{collection=\"" + prometheus_label_value(c->name) + "\"} " +
           std::to_string(c->models.disk_count() + c->models.annulus_count()) + "\n";
  header(out, "process_resident_memory_bytes", "gauge", "resident memory of the daemon");
  out += "process_resident_memory_bytes " + std::to_string(resident_memory_bytes()) + "\n";
  header(out, "reebdex_resident_file_memory_bytes", "gauge",
         "of the resident memory, pages of files (the charts file, the program) the kernel can "
         "take back");
  out +=
      "reebdex_resident_file_memory_bytes " + std::to_string(resident_file_memory_bytes()) + "\n";
  return out;
}

}  // namespace reebdex
