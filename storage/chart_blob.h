// A chart's 64 signature samples as stored: little-endian IEEE float32, exactly 256 bytes, the
// same on every platform so that an index file (or a copy of it on a replica) reads back the
// very floats that were written.
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/signatures/stretching_signature.h"

namespace reebdex {

constexpr std::size_t kChartBlobBytes = kSignatureSamples * 4;

std::string encode_chart_samples(const Signature& samples);
// "storage_corrupt" unless the BLOB is exactly kChartBlobBytes long.
Result<Signature> decode_chart_samples(std::string_view blob);

}  // namespace reebdex
