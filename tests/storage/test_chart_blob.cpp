// Chart samples as stored: 256 bytes of little-endian float32 that read back bit for bit
// (including -0, denormals, infinities and NaN payloads), and any other length is refused as
// "storage_corrupt".
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>

#include "storage/chart_blob.h"

namespace reebdex {
namespace {

Signature varied_samples() {
  Signature s{};
  for (int k = 0; k < kSignatureSamples; ++k) s[k] = 0.5f + 0.37f * float(k);
  s[1] = -0.0f;
  s[2] = std::numeric_limits<float>::denorm_min();
  s[3] = std::numeric_limits<float>::infinity();
  s[4] = std::bit_cast<float>(std::uint32_t(0x7fc01234));  // a NaN with a payload
  s[5] = std::numeric_limits<float>::max();
  return s;
}

TEST(ChartBlob, IsExactly256Bytes) {
  EXPECT_EQ(encode_chart_samples(varied_samples()).size(), 256u);
}

TEST(ChartBlob, IsLittleEndianFloat32) {
  Signature s{};
  s[0] = 1.0f;    // 0x3f800000
  s[63] = -2.0f;  // 0xc0000000
  const std::string blob = encode_chart_samples(s);
  EXPECT_EQ(blob.substr(0, 4), std::string("\x00\x00\x80\x3f", 4));
  EXPECT_EQ(blob.substr(252, 4), std::string("\x00\x00\x00\xc0", 4));
}

TEST(ChartBlob, RoundTripsEveryBit) {
  const Signature s = varied_samples();
  Result<Signature> back = decode_chart_samples(encode_chart_samples(s));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(std::memcmp(back->data(), s.data(), sizeof(Signature)), 0);
}

TEST(ChartBlob, WrongLengthsAreCorrupt) {
  const std::string blob = encode_chart_samples(varied_samples());
  for (std::size_t length :
       {std::size_t(0), std::size_t(4), std::size_t(255), std::size_t(257), std::size_t(512)}) {
    std::string damaged = blob;
    damaged.resize(length, 'x');
    Result<Signature> back = decode_chart_samples(damaged);
    ASSERT_FALSE(back) << length;
    EXPECT_EQ(back.error().code, "storage_corrupt");
    EXPECT_NE(back.error().message.find(std::to_string(length)), std::string::npos);
  }
}

}  // namespace
}  // namespace reebdex
