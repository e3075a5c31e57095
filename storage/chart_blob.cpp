#include "storage/chart_blob.h"

#include <bit>
#include <cstdint>
#include <limits>

namespace reebdex {

static_assert(sizeof(float) == 4 && std::numeric_limits<float>::is_iec559,
              "samples are stored as IEEE float32");

std::string encode_chart_samples(const Signature& samples) {
  std::string blob(kChartBlobBytes, '\0');
  for (int k = 0; k < kSignatureSamples; ++k) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(samples[k]);
    for (int byte = 0; byte < 4; ++byte)
      blob[std::size_t(4 * k + byte)] = static_cast<char>((bits >> (8 * byte)) & 0xffu);
  }
  return blob;
}

Result<Signature> decode_chart_samples(std::string_view blob) {
  if (blob.size() != kChartBlobBytes) {
    return make_error("storage_corrupt", "a chart's samples are " + std::to_string(blob.size()) +
                                             " bytes, expected " + std::to_string(kChartBlobBytes));
  }
  Signature samples{};
  for (int k = 0; k < kSignatureSamples; ++k) {
    std::uint32_t bits = 0;
    for (int byte = 0; byte < 4; ++byte)
      bits |= std::uint32_t(static_cast<unsigned char>(blob[std::size_t(4 * k + byte)]))
              << (8 * byte);
    samples[k] = std::bit_cast<float>(bits);
  }
  return samples;
}

}  // namespace reebdex
