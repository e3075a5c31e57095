#include "core/pipeline/collection_settings.h"

#include <array>
#include <charconv>
#include <cmath>

#include "core/matching/model_distance.h"

namespace reebdex {
namespace {

// One setting: its spec, its range (reals and integers) or names (choices), and where it lives.
struct SettingField {
  SettingSpec spec;
  double min = 0, max = 0;
  bool min_open = false;  // min itself is refused (a persistence of 0 would keep every branch)
  std::array<std::string_view, 5> choices{};
  double (*get)(const CollectionSettings&);  // a choice's index, a boolean's 0 or 1
  void (*set)(CollectionSettings&, double);
};

using S = CollectionSettings;
constexpr double kCount = 1e9;  // caps and counts: whatever an int64 and a size_t both hold

const std::array<SettingField, 24> kFields{{
    {{"persistence", SettingKind::real,
      "Reeb graph branches with an f-span below this fraction of max f are cancelled"},
     0,
     1,
     true,
     {},
     [](const S& s) { return s.analysis.signature.persistence_fraction; },
     [](S& s, double v) { s.analysis.signature.persistence_fraction = v; }},
    {{"feature_radius", SettingKind::real,
      "feature point neighbourhood, as a fraction of the geodesic diameter"},
     0,
     1,
     true,
     {},
     [](const S& s) { return s.analysis.signature.feature_points.radius_fraction; },
     [](S& s, double v) { s.analysis.signature.feature_points.radius_fraction = v; }},
    {{"span_floor", SettingKind::real,
      "chart lengths are normalised by at least this fraction of max f"},
     0,
     1,
     false,
     {},
     [](const S& s) { return s.analysis.signature.span_floor_fraction; },
     [](S& s, double v) { s.analysis.signature.span_floor_fraction = v; }},
    {{"max_vertices", SettingKind::integer, "meshes with more vertices are refused"},
     4,
     kCount,
     false,
     {},
     [](const S& s) { return double(s.analysis.read.max_vertices); },
     [](S& s, double v) {
       s.analysis.read.max_vertices = s.analysis.clean.max_vertices = std::size_t(v);
     }},
    {{"max_faces", SettingKind::integer, "meshes with more faces are refused"},
     4,
     kCount,
     false,
     {},
     [](const S& s) { return double(s.analysis.read.max_faces); },
     [](S& s, double v) { s.analysis.read.max_faces = std::size_t(v); }},
    {{"min_vertices", SettingKind::integer,
      "cleaned meshes with fewer vertices are subdivided until they have this many"},
     0,
     kCount,
     false,
     {},
     [](const S& s) { return double(s.analysis.min_vertices); },
     [](S& s, double v) { s.analysis.min_vertices = int(v); }},
    // Indexes written before simplification analysed every mesh whole.
    {{"simplify_above", SettingKind::integer,
      "meshes with more vertices are simplified to this many before analysis", true, "1000000000"},
     1000,
     kCount,
     false,
     {},
     [](const S& s) { return double(s.analysis.simplify_above); },
     [](S& s, double v) { s.analysis.simplify_above = int(v); }},
    {{"max_hole_area", SettingKind::real,
      "holes are filled when a cap is at most this fraction of the surface area"},
     0,
     1,
     false,
     {},
     [](const S& s) { return s.analysis.clean.max_hole_area_fraction; },
     [](S& s, double v) { s.analysis.clean.max_hole_area_fraction = v; }},
    // Indexes written before the wrap refused what cleaning could not mend.
    {{"repair", SettingKind::choice,
      "what cleaning cannot mend: strict (refused), auto (wrapped) or wrap (every mesh wrapped)",
      true, "strict"},
     0,
     0,
     false,
     {"strict", "auto", "wrap"},
     [](const S& s) { return double(int(s.analysis.repair)); },
     [](S& s, double v) { s.analysis.repair = RepairMode(int(v)); }},
    {{"wrap_resolution", SettingKind::integer,
      "voxels across the bounding box's diagonal of the volumetric wrap", true, "64"},
     16,
     1024,
     false,
     {},
     [](const S& s) { return double(s.analysis.wrap.resolution); },
     [](S& s, double v) { s.analysis.wrap.resolution = int(v); }},
    // Indexes written before the spectrum have none: 0 eigenvalues.
    {{"eigenvalues", SettingKind::integer,
      "Laplace-Beltrami eigenvalues kept of each model (0: no spectrum)", true, "0"},
     0,
     200,
     false,
     {},
     [](const S& s) { return double(s.analysis.spectrum.eigenvalues); },
     [](S& s, double v) { s.analysis.spectrum.eigenvalues = int(v); }},
    {{"spectrum_vertices", SettingKind::integer,
      "meshes with more vertices are simplified to this many for their spectrum", true, "5000"},
     500,
     100'000,  // the factorisation grows faster than the mesh: 100,000 is seconds already
     false,
     {},
     [](const S& s) { return double(s.analysis.spectrum.max_vertices); },
     [](S& s, double v) { s.analysis.spectrum.max_vertices = int(v); }},
    {{"chart_metric", SettingKind::choice,
      "chart distance: l1 (the paper's), log (L1 on log lambda) or attributes (HBA)"},
     0,
     0,
     false,
     {"l1", "log", "attributes"},
     [](const S& s) {
       return s.distance.metric == ChartMetric::signature_l1       ? 0.0
              : s.distance.metric == ChartMetric::signature_log_l1 ? 1.0
                                                                   : 2.0;
     },
     [](S& s, double v) {
       s.distance.metric = v == 0   ? ChartMetric::signature_l1
                           : v == 1 ? ChartMetric::signature_log_l1
                                    : ChartMetric::attributes_l1;
     }},
    {{"unmatched", SettingKind::choice,
      "price of a chart left unmatched: free, constant (unmatched_price) or neutral"},
     0,
     0,
     false,
     {"free", "constant", "neutral"},
     [](const S& s) { return double(int(s.distance.unmatched)); },
     [](S& s, double v) { s.distance.unmatched = UnmatchedCost(int(v)); }},
    {{"unmatched_price", SettingKind::real, "the constant price of an unmatched chart"},
     0,
     1e6,
     false,
     {},
     [](const S& s) { return s.distance.unmatched_price; },
     [](S& s, double v) { s.distance.unmatched_price = v; }},
    {{"area_weight", SettingKind::boolean, "weight each chart's cost by its area ratio"},
     0,
     0,
     false,
     {},
     [](const S& s) { return s.distance.area_weighted ? 1.0 : 0.0; },
     [](S& s, double v) { s.distance.area_weighted = v != 0; }},
    {{"attribute_weight", SettingKind::real,
      "adds this many times the area and f-span ratio distance to each chart distance"},
     0,
     1e6,
     false,
     {},
     [](const S& s) { return s.distance.attribute_weight; },
     [](S& s, double v) { s.distance.attribute_weight = v; }},
    {{"normalise", SettingKind::boolean, "divide a model distance by the larger chart count"},
     0,
     0,
     false,
     {},
     [](const S& s) { return s.distance.normalise_by_charts ? 1.0 : 0.0; },
     [](S& s, double v) { s.distance.normalise_by_charts = v != 0; }},
    {{"split_disks", SettingKind::boolean,
      "match disks around minima and around maxima of f only among themselves"},
     0,
     0,
     false,
     {},
     [](const S& s) { return s.distance.split_disks_by_extremum ? 1.0 : 0.0; },
     [](S& s, double v) { s.distance.split_disks_by_extremum = v != 0; }},
    // Indexes written before the spectrum ranked by charts alone.
    {{"ranking", SettingKind::choice,
      "ranking: rcu (Reeb charts), spectral (Laplace-Beltrami spectrum), rigid (panoramic "
      "views), fused (the three, rigid_weight fixed) or auto (rigid_weight from the collection)",
      true, "rcu"},
     0,
     0,
     false,
     {"rcu", "spectral", "rigid", "fused", "auto"},
     [](const S& s) { return s.automatic_rigid_weight ? 4.0 : double(int(s.distance.method)); },
     [](S& s, double v) {
       s.automatic_rigid_weight = int(v) == 4;
       s.distance.method = s.automatic_rigid_weight ? RankingMethod::fused : RankingMethod(int(v));
     }},
    {{"spectral_weight", SettingKind::real, "w of the fused distance rcu^(1-w) * spectral^w", true,
      "0.95"},
     0,
     1,
     false,
     {},
     [](const S& s) { return s.distance.spectral_weight; },
     [](S& s, double v) { s.distance.spectral_weight = v; }},
    // Indexes written before the rigid term fused the charts and the spectrum alone.
    {{"rigid_weight", SettingKind::real,
      "r of the fused distance intrinsic^(1-r) * rigid^r under ranking fused (auto chooses it)",
      true, "0"},
     0,
     1,
     false,
     {},
     [](const S& s) { return s.distance.rigid_weight; },
     [](S& s, double v) { s.distance.rigid_weight = v; }},
    // Indexes written before the choice compared log spectra by L2.
    {{"spectral_distance", SettingKind::choice,
      "spectral distance: log (L2 of log lambda), log_l1 (L1 of log lambda) or weyl (L2 of "
      "lambda_i / i, ShapeDNA)",
      true, "log"},
     0,
     0,
     false,
     {"log", "log_l1", "weyl"},
     [](const S& s) { return double(int(s.distance.spectral_form)); },
     [](S& s, double v) { s.distance.spectral_form = SpectralForm(int(v)); }},
    {{"signature_version", SettingKind::integer,
      "the version of the signature code that made the charts (set by reebdex)", false},
     1,
     1e6,
     false,
     {},
     [](const S& s) { return double(s.signature_version); },
     [](S& s, double v) { s.signature_version = int(v); }},
}};

const SettingField* find_field(std::string_view name) {
  for (const SettingField& f : kFields)
    if (f.spec.name == name) return &f;
  return nullptr;
}

std::string number_text(double value) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

std::string field_text(const SettingField& f, const CollectionSettings& s) {
  const double v = f.get(s);
  switch (f.spec.kind) {
    case SettingKind::real:
      return number_text(v);
    case SettingKind::integer:
      return std::to_string((long long)v);
    case SettingKind::boolean:
      return v != 0 ? "true" : "false";
    case SettingKind::choice:
      return std::string(f.choices[std::size_t(v)]);
  }
  return {};
}

Error invalid(const SettingField& f, std::string_view text, const std::string& expected) {
  return make_error("invalid_setting", std::string(f.spec.name) + " is " + expected + ", not '" +
                                           std::string(text.substr(0, 64)) + "'");
}

std::string range_text(const SettingField& f) {
  const std::string low =
      f.spec.kind == SettingKind::integer ? std::to_string((long long)f.min) : number_text(f.min);
  const std::string high =
      f.spec.kind == SettingKind::integer ? std::to_string((long long)f.max) : number_text(f.max);
  return std::string(f.min_open ? "greater than " : "from ") + low +
         (f.min_open ? " and at most " : " to ") + high;
}

// The value of `text` for the field, or an error naming it.
Result<double> parse_value(const SettingField& f, std::string_view text) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  switch (f.spec.kind) {
    case SettingKind::boolean:
      if (text == "true" || text == "1") return 1.0;
      if (text == "false" || text == "0") return 0.0;
      return invalid(f, text, "true or false");
    case SettingKind::choice:
      for (std::size_t i = 0; i < f.choices.size(); ++i)
        if (!f.choices[i].empty() && f.choices[i] == text) return double(i);
      {
        std::string names;
        for (std::string_view c : f.choices)
          if (!c.empty()) names += (names.empty() ? "" : ", ") + std::string(c);
        return invalid(f, text, "one of " + names);
      }
    case SettingKind::integer: {
      long long v = 0;
      const auto [end, ec] = std::from_chars(first, last, v);
      if (ec != std::errc() || end != last || double(v) < f.min || double(v) > f.max)
        return invalid(f, text, "an integer " + range_text(f));
      return double(v);
    }
    case SettingKind::real: {
      double v = 0;
      const auto [end, ec] = std::from_chars(first, last, v);
      if (ec != std::errc() || end != last || !std::isfinite(v) || v < f.min || v > f.max ||
          (f.min_open && v == f.min))
        return invalid(f, text, "a number " + range_text(f));
      return v;
    }
  }
  return invalid(f, text, "a value");
}

}  // namespace

std::span<const SettingSpec> collection_setting_specs() {
  static const auto specs = [] {
    std::array<SettingSpec, kFields.size()> out{};
    for (std::size_t i = 0; i < kFields.size(); ++i) out[i] = kFields[i].spec;
    return out;
  }();
  return specs;
}

const SettingSpec* find_setting(std::string_view name) {
  const SettingField* f = find_field(name);
  return f ? &f->spec : nullptr;
}

SettingTexts setting_texts(const CollectionSettings& settings) {
  SettingTexts out;
  for (const SettingField& f : kFields)
    out.emplace_back(std::string(f.spec.name), field_text(f, settings));
  return out;
}

std::string setting_text(const CollectionSettings& settings, std::string_view name) {
  const SettingField* f = find_field(name);
  return f ? field_text(*f, settings) : std::string();
}

std::optional<Error> set_setting(CollectionSettings& settings, std::string_view name,
                                 std::string_view text, bool internal) {
  const SettingField* f = find_field(name);
  if (!f) {
    std::string known;
    for (const SettingField& field : kFields)
      if (field.spec.user_settable)
        known += (known.empty() ? "" : ", ") + std::string(field.spec.name);
    return make_error("invalid_setting", "unknown setting '" + std::string(name.substr(0, 64)) +
                                             "' (settings: " + known + ")");
  }
  Result<double> value = parse_value(*f, text);
  if (!value) return value.error();
  // Settings read back from a collection may be given again (a copy of one collection's
  // settings for another): reebdex's own only with the value it would set itself.
  if (!f->spec.user_settable && !internal && *value != f->get(CollectionSettings{}))
    return make_error("invalid_setting", std::string(f->spec.name) + " is set by reebdex (" +
                                             field_text(*f, CollectionSettings{}) +
                                             "), not by a request");
  f->set(settings, *value);
  return std::nullopt;
}

std::optional<Error> set_settings(CollectionSettings& settings, const SettingTexts& changes,
                                  bool internal) {
  for (const auto& [name, text] : changes)
    if (auto refused = set_setting(settings, name, text, internal)) return refused;
  if (uses_spectrum(settings.distance) && settings.analysis.spectrum.eigenvalues == 0)
    return make_error("invalid_setting", "ranking " + setting_text(settings, "ranking") +
                                             " ranks by the spectrum: eigenvalues must be at "
                                             "least 1");
  return std::nullopt;
}

std::vector<std::string> differing_settings(const CollectionSettings& a,
                                            const CollectionSettings& b) {
  std::vector<std::string> out;
  for (const SettingField& f : kFields)
    if (field_text(f, a) != field_text(f, b)) out.emplace_back(f.spec.name);
  return out;
}

}  // namespace reebdex
