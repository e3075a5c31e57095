#include "server/remote_import.h"

#include <httplib.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "api/url_text.h"
#include "server/progress_bar.h"

namespace reebdex {
namespace {

using nlohmann::json;

httplib::Headers headers_for(const RemoteImport& how) {
  if (how.key.empty()) return {};
  return {{"Authorization", "Bearer " + how.key}};
}

std::string said(const httplib::Result& r) {
  if (!r) return "no answer (" + httplib::to_string(r.error()) + ")";
  const json body = json::parse(r->body, nullptr, false);
  if (body.is_object() && body.contains("error"))
    return std::to_string(r->status) + " " + body["error"].value("code", "") + ": " +
           body["error"].value("message", "");
  return std::to_string(r->status) + " " + r->body.substr(0, 200);
}

bool ensure_collection(httplib::Client& client, const RemoteImport& how) {
  auto r = client.Post("/v1/collections", headers_for(how), json{{"name", how.collection}}.dump(),
                       "application/json");
  if (r && (r->status == 201 || r->status == 409)) return true;  // made, or there already
  std::fprintf(stderr, "reebdex: cannot create collection %s at %s: %s\n", how.collection.c_str(),
               how.url.c_str(), said(r).c_str());
  return false;
}

// The files [begin, end) as one import's parts; false (said) when one cannot be read.
httplib::MultipartFormDataItems batch_parts(const std::vector<MeshFile>& files, std::size_t begin,
                                            std::size_t end,
                                            const std::map<std::string, std::string>& labels,
                                            RemoteTally& tally) {
  httplib::MultipartFormDataItems items;
  std::string ids, label_lines;
  for (std::size_t i = begin; i < end; ++i) {
    auto bytes = file_bytes(files[i].path);
    if (!bytes) {
      tally.failures[bytes.error().code].push_back(files[i].path + ": " + bytes.error().message);
      continue;
    }
    const std::string name = std::filesystem::path(files[i].path).filename().string();
    items.push_back({"mesh", std::move(*bytes), name, "application/octet-stream"});
    ids += files[i].id + "\n";
    const auto label = labels.find(name);
    label_lines += (label == labels.end() ? std::string() : label->second) + "\n";
  }
  items.push_back({"ids", ids, "", ""});
  items.push_back({"labels", label_lines, "", ""});
  return items;
}

// Why `report` is not of the task `started` describes, or empty: a daemon started again gives
// other ids, and a report of another import (another collection's) must not be taken for ours.
std::string other_task(const json& started, const json& report) {
  for (const char* key : {"id", "collection", "total"}) {
    const json want = started.contains(key) ? started[key] : json();
    const json got = report.contains(key) ? report[key] : json();
    if (got != want)
      return std::string("its ") + key + " is " + got.dump() + ", not " + want.dump();
  }
  return "";
}

// Follows the task `started` (the import's answer) until it ends, moving the progress line; its
// last report, or null when the task is lost or the daemon answers for another one.
json follow(httplib::Client& client, const RemoteImport& how, const json& started,
            ProgressBar& progress, std::size_t before) {
  const std::string location = "/v1/tasks/" + percent_encode_segment(started.value("id", ""));
  for (;;) {
    auto r = client.Get(location, headers_for(how));
    const json report = r && r->status == 200 ? json::parse(r->body, nullptr, false) : json();
    if (!report.is_object()) {
      std::fprintf(stderr, "reebdex: lost the task %s: %s\n", location.c_str(), said(r).c_str());
      return json();
    }
    if (const std::string why = other_task(started, report); !why.empty()) {
      std::fprintf(stderr, "reebdex: %s answers for another task than the import started (%s)\n",
                   location.c_str(), why.c_str());
      return json();
    }
    progress.advance(before + report.value("done", std::size_t(0)) +
                     report.value("failed", std::size_t(0)));
    if (report.value("state", "") != "running") return report;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

// The files [begin, end) refused as a batch (413: larger than the daemon takes, 400): each one
// a failure with the answer's code, so that the other batches still go.
void batch_refused(const std::vector<MeshFile>& files, std::size_t begin, std::size_t end,
                   const httplib::Result& r, RemoteTally& tally) {
  const json body = json::parse(r->body, nullptr, false);
  const std::string code = body.is_object() && body.contains("error") && body["error"].is_object()
                               ? body["error"].value("code", "refused")
                               : "refused";
  for (std::size_t i = begin; i < end; ++i)
    tally.failures[code].push_back(files[i].path + ": the import was refused: " + said(r));
}

int import_batches(httplib::Client& client, const RemoteImport& how,
                   const std::vector<MeshFile>& files,
                   const std::map<std::string, std::string>& labels, RemoteTally& tally);

}  // namespace

int import_into_daemon(const RemoteImport& how, const std::vector<MeshFile>& files,
                       const std::map<std::string, std::string>& labels, RemoteTally& tally) {
  httplib::Client client(how.url);
  client.set_url_encode(false);  // the paths are encoded here
  client.set_read_timeout(600, 0);
  client.set_write_timeout(600, 0);
  if (!client.is_valid()) {
    std::fprintf(stderr, "reebdex: --url %s: give http://HOST:PORT\n", how.url.c_str());
    return 1;
  }
  if (!ensure_collection(client, how)) return 1;
  try {
    return import_batches(client, how, files, labels, tally);
  } catch (const json::exception& e) {  // an answer of another shape (a proxy's?)
    std::fprintf(stderr, "reebdex: an answer from %s was not reebdex's: %s\n", how.url.c_str(),
                 e.what());
    return 1;
  }
}

namespace {

int import_batches(httplib::Client& client, const RemoteImport& how,
                   const std::vector<MeshFile>& files,
                   const std::map<std::string, std::string>& labels, RemoteTally& tally) {
  ProgressBar progress("importing", files.size());
  std::size_t handled = 0;
  for (std::size_t begin = 0; begin < files.size();) {
    // A batch takes files while they fit in batch_bytes, up to batch_files (a larger file goes
    // alone, and the daemon says if it is too large).
    std::size_t end = begin, bytes = 0;
    while (end < files.size() && end - begin < how.batch_files) {
      std::error_code error;
      const std::size_t size = std::size_t(std::filesystem::file_size(files[end].path, error));
      if (end > begin && bytes + size > how.batch_bytes) break;
      bytes += size;
      ++end;
    }
    const std::size_t first = begin;
    httplib::MultipartFormDataItems parts = batch_parts(files, begin, end, labels, tally);
    const std::size_t unread = (end - begin) - (parts.size() - 2);
    handled += unread;
    begin = end;
    if (parts.size() == 2) continue;  // nothing readable in this batch
    auto r = client.Post("/v1/collections/" + percent_encode_segment(how.collection) + "/import",
                         headers_for(how), parts);
    if (r && (r->status == 413 || r->status == 400)) {
      batch_refused(files, first, end, r, tally);
      handled += end - first - unread;
      progress.advance(handled);
      continue;
    }
    if (!r || r->status != 202) {
      std::fprintf(stderr, "reebdex: the import was refused: %s\n", said(r).c_str());
      return 1;
    }
    const json started = json::parse(r->body, nullptr, false);
    if (!started.is_object() || !started.contains("id") || !started["id"].is_string()) {
      std::fprintf(stderr, "reebdex: the import's answer names no task: %s\n", said(r).c_str());
      return 1;
    }
    const json report = follow(client, how, started, progress, handled);
    if (!report.is_object()) return 1;
    tally.done += report.value("done", std::size_t(0));
    for (const json& f : report.value("failures", json::array()))
      tally.failures[f.value("code", "")].push_back(f.value("id", "") + ": " +
                                                    f.value("message", ""));
    handled += report.value("total", std::size_t(0));
  }
  progress.finish();
  return tally.failures.empty() ? 0 : 1;
}

}  // namespace

}  // namespace reebdex
