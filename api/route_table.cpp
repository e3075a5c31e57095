#include "api/route_table.h"

#include <regex>
#include <vector>

#include "api/routes/route_groups.h"

namespace reebdex {
namespace {

const std::vector<std::regex>& compiled_routes() {
  static const std::vector<std::regex> compiled = [] {
    std::vector<std::regex> out;
    for (const RouteSpec& r : route_table()) out.emplace_back(route_regex(r.path));
    return out;
  }();
  return compiled;
}

}  // namespace

std::span<const RouteSpec> route_table() {
  // Joined once, on first use: each group is constant data of its own file.
  static const std::vector<RouteSpec> table = [] {
    std::vector<RouteSpec> out;
    for (const std::span<const RouteSpec> group :
         {daemon_routes(), collection_routes(), model_routes(), search_routes(), snapshot_routes(),
          alias_routes(), import_routes()})
      out.insert(out.end(), group.begin(), group.end());
    return out;
  }();
  return table;
}

std::string route_regex(std::string_view path_template) {
  std::string out;
  for (std::size_t i = 0; i < path_template.size(); ++i) {
    const char c = path_template[i];
    if (c == '{') {
      const std::size_t end = path_template.find('}', i);
      out += "([^/]+)";
      i = end;
    } else if (std::string_view("\\^$.|?*+()[]").find(c) != std::string_view::npos) {
      out += '\\';
      out += c;
    } else {
      out += c;
    }
  }
  return out;
}

const RouteSpec* find_route(std::string_view method, const std::string& path) {
  const auto routes = route_table();
  const auto& compiled = compiled_routes();
  for (std::size_t i = 0; i < routes.size(); ++i)
    if (routes[i].method == method && std::regex_match(path, compiled[i])) return &routes[i];
  return nullptr;
}

bool path_has_other_methods(const std::string& path, std::string* allow) {
  const auto routes = route_table();
  const auto& compiled = compiled_routes();
  bool any = false;
  for (std::size_t i = 0; i < routes.size(); ++i) {
    if (!std::regex_match(path, compiled[i])) continue;
    if (allow) {
      if (any) *allow += ", ";
      *allow += routes[i].method;
    }
    any = true;
  }
  return any;
}

}  // namespace reebdex
