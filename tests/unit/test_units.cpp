#include <gtest/gtest.h>

#include "vp/config/units.h"

using namespace vp;

TEST(Units, DurationsParseExactlyToPicoseconds) {
  EXPECT_EQ(parse_duration("10 ms", nullptr)->ps, 10'000'000'000ull);
  EXPECT_EQ(parse_duration("1.5us", nullptr)->ps, 1'500'000ull);
  EXPECT_EQ(parse_duration("40 ns", nullptr)->ps, 40'000ull);
  EXPECT_EQ(parse_duration("2 s", nullptr)->ps, 2'000'000'000'000ull);
  EXPECT_EQ(parse_duration("7ps", nullptr)->ps, 7ull);
  EXPECT_EQ(parse_duration("0", nullptr)->ps, 0ull);
  EXPECT_EQ(parse_duration("1e3 ns", nullptr)->ps, 1'000'000ull);
}

TEST(Units, DurationsRejectAmbiguousOrUnknownText) {
  std::string why;
  EXPECT_FALSE(parse_duration("10", &why));
  EXPECT_NE(why.find("expected a duration"), std::string::npos);
  EXPECT_FALSE(parse_duration("5 ks", nullptr));
  EXPECT_FALSE(parse_duration("-1 ms", nullptr));
  EXPECT_FALSE(parse_duration("ms", nullptr));
  EXPECT_FALSE(parse_duration("1.2.3 ms", nullptr));
}

TEST(Units, FrequenciesAreWholeHertz) {
  EXPECT_EQ(parse_frequency("25.175 MHz", nullptr)->hz, 25'175'000ull);
  EXPECT_EQ(parse_frequency("533.333333 MHz", nullptr)->hz, 533'333'333ull);
  EXPECT_EQ(parse_frequency("150MHz", nullptr)->hz, 150'000'000ull);
  EXPECT_EQ(parse_frequency("1 GHz", nullptr)->hz, 1'000'000'000ull);
  EXPECT_EQ(parse_frequency("32.768 kHz", nullptr)->hz, 32'768ull);
  EXPECT_FALSE(parse_frequency("25 MHZ", nullptr));
  EXPECT_FALSE(parse_frequency("25", nullptr));
}

TEST(Units, ByteSizes) {
  EXPECT_EQ(parse_byte_size("4 KiB", nullptr)->bytes, 4096ull);
  EXPECT_EQ(parse_byte_size("512MiB", nullptr)->bytes, 512ull << 20);
  EXPECT_EQ(parse_byte_size("4096", nullptr)->bytes, 4096ull);
  EXPECT_EQ(parse_byte_size("0x1000", nullptr)->bytes, 4096ull);
  EXPECT_EQ(parse_byte_size("2 kB", nullptr)->bytes, 2000ull);
  EXPECT_FALSE(parse_byte_size("1.5 KiB", nullptr));
  EXPECT_FALSE(parse_byte_size("4 kib", nullptr));
}

TEST(Units, IntegersAreStrict) {
  EXPECT_EQ(*parse_uint("0x10000000", nullptr), 0x10000000ull);
  EXPECT_EQ(*parse_uint("42", nullptr), 42ull);
  std::string why;
  EXPECT_FALSE(parse_uint("-1", &why));
  EXPECT_FALSE(parse_uint("1.5", nullptr));
  EXPECT_FALSE(parse_uint("", nullptr));
  EXPECT_FALSE(parse_uint("99999999999999999999999", &why));
  EXPECT_NE(why.find("too large"), std::string::npos);
  EXPECT_EQ(*parse_int("-7", nullptr), -7);
  EXPECT_EQ(*parse_real("0.25", nullptr), 0.25);
  EXPECT_FALSE(parse_real("nan", nullptr));
  EXPECT_FALSE(parse_bool("yes", nullptr));
  EXPECT_TRUE(*parse_bool("true", nullptr));
}

TEST(Units, CanonicalTextReadsBackToTheSameValue) {
  EXPECT_EQ(format_duration(Duration{16'683'217'478'000ull}), "16.683217478 s");
  EXPECT_EQ(format_duration(Duration{16'683'217'478ull}), "16.683217478 ms");
  EXPECT_EQ(format_duration(Duration{0}), "0 s");
  EXPECT_EQ(format_duration(Duration{1500}), "1.5 ns");
  EXPECT_EQ(format_duration(Duration{7}), "7 ps");
  EXPECT_EQ(format_frequency(Frequency{25'175'000}), "25.175 MHz");
  EXPECT_EQ(format_frequency(Frequency{533'333'333}), "533.333333 MHz");
  EXPECT_EQ(format_byte_size(ByteSize{512ull << 20}), "512 MiB");
  EXPECT_EQ(format_byte_size(ByteSize{1000}), "1000 B");
  EXPECT_EQ(format_hex(0x100000), "0x00100000");
  for (uint64_t ps : {1ull, 999ull, 1'000ull, 123'456'789ull, 10'000'000'000ull}) {
    EXPECT_EQ(parse_duration(format_duration(Duration{ps}), nullptr)->ps, ps);
  }
  for (uint64_t hz : {1ull, 32'768ull, 25'175'000ull, 666'666'687ull, 2'000'000'000ull}) {
    EXPECT_EQ(parse_frequency(format_frequency(Frequency{hz}), nullptr)->hz, hz);
  }
  EXPECT_EQ(*parse_real(format_real(0.1), nullptr), 0.1);
}
