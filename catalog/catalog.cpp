#include "catalog/catalog.h"

#include <chrono>
#include <filesystem>

#include "storage/name_validation.h"

namespace reebdex {

Result<MeshAnalysis> analyse_at_once(std::string_view bytes, MeshFormat format,
                                     const AnalysisOptions& options, double* ms) {
  const auto start = std::chrono::steady_clock::now();
  Result<MeshAnalysis> analysis = analyse_mesh_bytes(bytes, format, options);
  if (ms)
    *ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return analysis;
}

Catalog::Catalog(ModelIndex& index, CatalogOptions options_, MeshAnalyser analyser)
    : options(std::move(options_)), index_(index), analyser_(std::move(analyser)) {
  if (!analyser_) analyser_ = analyse_at_once;
}

Result<MeshAnalysis> Catalog::analyse(std::string_view bytes, MeshFormat format,
                                      const AnalysisOptions& options, double* ms) const {
  double ignored = 0;
  return analyser_(bytes, format, options, ms ? ms : &ignored);
}

Result<bool> Catalog::write_copy(const std::string& path) {
  return index_.write_copy(path);
}

std::string default_model_id(const std::string& filename, std::string_view bytes) {
  std::string id = std::filesystem::path(filename).stem().string();
  // A stem no model may be named by ("." of "..off", a control character) is not asked for: the
  // bytes name the model instead.
  if ((id.empty() || check_name(id, "model id")) && !bytes.empty())
    id = sha256_hex(bytes).substr(0, 16);
  return id;
}

}  // namespace reebdex
