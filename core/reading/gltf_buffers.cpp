#include "core/reading/gltf_buffers.h"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

#include "core/reading/gltf_json.h"

namespace reebdex {
namespace {

using nlohmann::json;

bool is_data_uri(const json& uri) {
  return uri.is_string() && uri.get_ref<const std::string&>().rfind("data:", 0) == 0;
}

const json* external_buffer_uri(const json& buffer) {
  if (!buffer.is_object()) return nullptr;
  auto uri = buffer.find("uri");
  if (uri == buffer.end() || !uri->is_string() || is_data_uri(*uri)) return nullptr;
  return &*uri;
}

std::string percent_decoded(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    auto hex = [](char c) {
      return c >= '0' && c <= '9'   ? c - '0'
             : c >= 'a' && c <= 'f' ? c - 'a' + 10
             : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                    : -1;
    };
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out.push_back(char(hex(uri[i + 1]) * 16 + hex(uri[i + 2])));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

std::string base64(std::string_view bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k)
      v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k)
      out.push_back(k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=');
  }
  return out;
}

// Texture references ("baseColorTexture", "normalTexture", in extensions too) would point at
// the dropped textures. Depth-capped: materials are shallow, a hostile file need not be.
void drop_texture_references(json& value, int depth = 0) {
  if (depth > 32) return;
  if (value.is_array()) {
    for (json& item : value) drop_texture_references(item, depth + 1);
    return;
  }
  if (!value.is_object()) return;
  for (auto it = value.begin(); it != value.end();) {
    const std::string& key = it.key();
    if (key.size() >= 7 && key.compare(key.size() - 7, 7, "Texture") == 0) {
      it = value.erase(it);
    } else {
      drop_texture_references(*it, depth + 1);
      ++it;
    }
  }
}

// An image that is a separate file: it is dropped with the others (reebdex reads geometry only),
// rather than the whole file refused by the reader (gltf_external_references.h).
bool names_external_image(const json& root) {
  const auto images = root.find("images");
  if (images == root.end() || !images->is_array()) return false;
  for (const json& image : *images)
    if (external_buffer_uri(image)) return true;
  return false;
}

Error refused(const std::string& uri, const std::string& why) {
  return make_error("mesh_buffer_missing", "the glTF buffer \"" + uri + "\" " + why);
}

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

}  // namespace

Result<std::string> embed_gltf_buffers(std::string_view gltf, const GltfBufferLoader& load) {
  Result<json> parsed = parse_gltf_json(gltf);
  if (!parsed) return parsed.error();
  json& root = *parsed;
  auto buffers = root.find("buffers");
  std::set<std::string> embedded;
  if (buffers != root.end() && buffers->is_array()) {
    for (json& buffer : *buffers) {
      const json* uri = external_buffer_uri(buffer);
      if (!uri) continue;
      const std::string name = percent_decoded(uri->get<std::string>());
      // Once each: the embedded bytes are then at most the files' (or parts') own.
      if (!embedded.insert(name).second)
        return make_error("mesh_expansion_limit",
                          "the glTF names the buffer file \"" + name +
                              "\" more than once: each file is embedded once; make the buffers "
                              "that share it one buffer");
      Result<std::string> bytes = load(name);
      if (!bytes) return bytes.error();
      buffer["uri"] = "data:application/octet-stream;base64," + base64(*bytes);
    }
  }
  if (embedded.empty() && !names_external_image(root)) return std::string(gltf);
  for (const char* key : {"images", "textures", "samplers"}) root.erase(key);
  if (auto materials = root.find("materials"); materials != root.end())
    drop_texture_references(*materials);
  return root.dump();
}

GltfBufferLoader folder_buffer_loader(std::string folder) {
  return [folder = std::move(folder)](const std::string& uri) -> Result<std::string> {
    if (uri.empty() || uri[0] == '/' || uri.find('\\') != std::string::npos ||
        uri.find(':') != std::string::npos)
      return refused(uri, "is not a relative file name: only files beside the .gltf are read");
    for (std::size_t begin = 0; begin <= uri.size();) {
      std::size_t end = uri.find('/', begin);
      if (end == std::string::npos) end = uri.size();
      if (uri.compare(begin, end - begin, "..") == 0)
        return refused(uri, "leaves the .gltf's folder (\"..\"): only files beside it are read");
      // One spelling per file, so that a file named twice is seen as such (embedded once).
      if (end == begin || uri.compare(begin, end - begin, ".") == 0)
        return refused(uri, "has an empty or \".\" segment: name the file plainly");
      begin = end + 1;
    }
    const std::string path = (folder.empty() ? std::string(".") : folder) + "/" + uri;
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
    if (!file) return refused(uri, "cannot be opened (" + path + ")");
    std::string bytes;
    char chunk[1 << 16];
    std::size_t n = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) bytes.append(chunk, n);
    if (std::ferror(file.get())) return refused(uri, "cannot be read (" + path + ")");
    return bytes;
  };
}

}  // namespace reebdex
