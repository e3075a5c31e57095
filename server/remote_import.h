// `reebdex index --url http://HOST:PORT`: the files sent to a running daemon as imports
// (POST /v1/collections/{c}/import, docs/api.md, Imports) in batches within its body limit, each
// followed as a task until it ends, with one progress line for all of them.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "server/mesh_files.h"

namespace reebdex {

struct RemoteImport {
  std::string url;         // http://host:port
  std::string key;         // the admin key, or empty for a daemon without keys
  std::string collection;  // created if missing
  std::size_t batch_bytes = std::size_t(48) << 20;  // under the daemon's default 64 MiB limit
  std::size_t batch_files = 200;
};

struct RemoteTally {
  std::size_t done = 0;
  std::map<std::string, std::vector<std::string>> failures;  // code -> "id: message"
};

// Exit code 0 when every file was stored; 1 otherwise (the failures in `tally`), or when the
// daemon cannot be reached or refuses (said on stderr).
int import_into_daemon(const RemoteImport& how, const std::vector<MeshFile>& files,
                       const std::map<std::string, std::string>& labels, RemoteTally& tally);

}  // namespace reebdex
