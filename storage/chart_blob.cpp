#include "storage/chart_blob.h"

#include "storage/little_endian_floats.h"

namespace reebdex {

std::string encode_chart_samples(const Signature& samples) {
  return encode_little_endian(std::span<const float>(samples));
}

Result<Signature> decode_chart_samples(std::string_view blob) {
  Signature samples{};
  if (!decode_little_endian(blob, std::span<float>(samples)))
    return make_error("storage_corrupt", "a chart's samples are " + std::to_string(blob.size()) +
                                             " bytes, expected " + std::to_string(kChartBlobBytes));
  return samples;
}

}  // namespace reebdex
