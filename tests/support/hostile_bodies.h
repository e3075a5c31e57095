// Request bodies that are not what they claim: junk bytes, cut and edited files, gzip bombs, PLY
// and STL headers announcing data that never comes, JSON nested past any sane depth.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace reebdex::testing {

// Bytes that are no mesh format: every byte value, in a fixed scrambled order.
std::string binary_junk(std::size_t n);
// The first `share` of the bytes.
std::string truncated(const std::string& bytes, double share);
// `text` with its line `n` (from 0) replaced by `line`.
std::string with_line(const std::string& text, int n, const std::string& line);
// gzip (RFC 1952) of the bytes, as a client's Content-Encoding: gzip body.
std::string gzip(const std::string& bytes);
// `megabytes` MiB of zeros, gzip-compressed a MiB at a time (about 1 KiB per MiB).
std::string gzip_bomb(int megabytes);
// An ASCII or binary PLY header (`format`) announcing vertices and faces, and no data.
std::string ply_header_only(const std::string& format, long vertices, long faces);
// A binary STL header announcing `triangles` and holding none.
std::string stl_header_only(std::uint32_t triangles);
// {"name": [[[...]]]} with `depth` nested arrays.
std::string nested_json(int depth);

}  // namespace reebdex::testing
