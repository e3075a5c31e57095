// Reindexing a collection: every stored mesh analysed again with the new settings while searches
// go on against the published charts, then everything swapped in one transaction
// (ModelIndex::replace_charts). Models written meanwhile are analysed again before the swap.
#include <chrono>

#include "catalog/catalog.h"
#include "core/base/parallel_for.h"

namespace reebdex {
namespace {

// Each round analyses the models written since the previous one; writes would have to outpace
// the analyses this many times over for a reindex to give up.
constexpr int kReindexRounds = 8;
constexpr std::size_t kFailuresNamed = 5;
// Writes are held back for the last catch-up from the second round on, or once this few models
// are left to analyse again: enough to finish while writes keep coming, short enough not to
// keep them waiting long.
constexpr std::size_t kGatedCatchUp = 8;

// Marks a collection as being reindexed for as long as it lives.
class ReindexClaim {
 public:
  ReindexClaim(std::mutex& mutex, std::set<std::string>& running, std::string name)
      : mutex_(mutex), running_(running), name_(std::move(name)) {
    std::lock_guard<std::mutex> lock(mutex_);
    claimed_ = running_.insert(name_).second;
  }
  ~ReindexClaim() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (claimed_) running_.erase(name_);
  }
  bool claimed() const { return claimed_; }

 private:
  std::mutex& mutex_;
  std::set<std::string>& running_;
  std::string name_;
  bool claimed_ = false;
};

struct RoundFailures {
  std::size_t count = 0;
  std::string named;  // the first few, "id: code (message)"

  void add(const std::string& id, const Error& e) {
    if (count++ < kFailuresNamed)
      named += (named.empty() ? "" : "; ") + id + ": " + e.code + " (" + e.message + ")";
  }
};

}  // namespace

Result<ReindexReport> Catalog::reindex(const std::string& collection, const SettingTexts& changes,
                                       const ReindexProgress& progress) {
  const auto start = std::chrono::steady_clock::now();
  const ReindexClaim claim(reindexing_mutex_, reindexing_, collection);
  if (!claim.claimed())
    return make_error("reindex_running", "collection " + collection + " is being reindexed");
  const auto found = published(collection);
  if (!found) return found.error();
  const CollectionSnapshot& before = **found;
  CollectionSettings next = before.settings;
  if (auto refused = set_settings(next, changes)) return *refused;
  next.signature_version = kSignatureVersion;

  ReindexReport report;
  report.changed_settings = differing_settings(before.settings, next);
  RebuiltCollection rebuilt;
  std::vector<std::string> todo = before.models.ids();
  std::optional<WriteGate::Closure> gate_closed;
  for (int round = 0; round < kReindexRounds; ++round) {
    std::vector<std::optional<RebuiltCharts>> fresh(todo.size());
    RoundFailures failures;
    std::mutex mutex;
    std::size_t done = 0;
    parallel_for(todo.size(), options.reindex_threads, [&](std::size_t i) {
      Result<StoredMesh> mesh = index_.mesh(collection, todo[i]);
      std::optional<Error> failure;
      if (!mesh) {
        // Deleted since: nothing to rebuild (the swap checks the models that are there).
        if (mesh.error().code != "model_not_found") failure = mesh.error();
      } else if (Result<MeshAnalysis> a = analyse(mesh->bytes, mesh->format, next.analysis); !a) {
        failure = a.error();
      } else {
        fresh[i] = rebuilt_charts(todo[i], mesh->content_hash, *a);
      }
      std::lock_guard<std::mutex> lock(mutex);
      if (failure) failures.add(todo[i], *failure);
      ++done;
      if (progress) progress(done, todo.size());
    });
    report.analyses += todo.size();
    if (failures.count > 0)
      return make_error("reindex_failed", std::to_string(failures.count) + " of " +
                                              std::to_string(todo.size()) +
                                              " models cannot be read (model_damaged) or analysed "
                                              "with these settings, so collection " +
                                              collection + " is unchanged: " + failures.named);
    for (auto& r : fresh)
      if (r) rebuilt[r->id] = std::move(*r);
    Result<ReplaceOutcome> outcome =
        index_.replace_charts(collection, next, version_of(before), rebuilt);
    if (!outcome) return outcome.error();
    if (outcome->replaced) {
      report.info = std::move(outcome->info);
      report.models = std::size_t(report.info.models);
      report.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return report;
    }
    todo = std::move(outcome->changed_ids);
    if (!gate_closed && (round >= 1 || todo.size() <= kGatedCatchUp))
      gate_closed.emplace(write_gate_);
  }
  return make_error("reindex_contended",
                    "collection " + collection + " changed during " +
                        std::to_string(kReindexRounds) +
                        " rounds of reindexing; try again when writes are fewer");
}

}  // namespace reebdex
