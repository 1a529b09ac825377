// tests/unit/apps/common/text_buffer_test.cpp — bounded formatting of console text and numbers.
// SPDX-License-Identifier: Apache-2.0
#include "apps/common/text_buffer.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace {

TEST(TextBufferTest, FormatsUnsignedNumbersOverTheWholeRange) {
  const uint32_t values[] = {0,      1,      9,          10,          99,         100,   1000,
                             9999,   10000,  10001,      65535,       65536,      99999, 100000,
                             100009, 999999, 1000000000, 4000000000U, 4294967295U};
  for (uint32_t v : values) {
    char storage[16];
    common::TextBuffer text(storage, sizeof storage);
    text.appendUnsigned(v);
    EXPECT_EQ(std::string(text.text()), std::to_string(v));
    EXPECT_FALSE(text.hasOverflowed());
  }
  // Every digit pattern around the 16-bit path's boundary at 10,000, and a stride through the
  // rest of the range.
  for (uint64_t v = 0; v <= UINT32_MAX; v += v < 200000 ? 1 : 982451653) {
    char storage[16];
    common::TextBuffer text(storage, sizeof storage);
    text.appendUnsigned(static_cast<uint32_t>(v));
    ASSERT_EQ(std::string(text.text()), std::to_string(v));
  }
}

TEST(TextBufferTest, FormatsSignedNumbersIncludingTheMostNegative) {
  const int32_t values[] = {0, -1, 42, -32768, 2147483647, INT32_MIN};
  for (int32_t v : values) {
    char storage[16];
    common::TextBuffer text(storage, sizeof storage);
    text.appendSigned(v);
    EXPECT_EQ(std::string(text.text()), std::to_string(v));
  }
}

TEST(TextBufferTest, FieldsAreSpaceSeparatedKeyValuePairs) {
  char storage[64];
  common::TextBuffer text(storage, sizeof storage);
  text.append("kernel").appendField("ticks", 1000).appendField("tick_overruns", 0);
  EXPECT_STREQ(text.text(), "kernel ticks=1000 tick_overruns=0");
  text.clear();
  text.appendField("a", 1);
  EXPECT_STREQ(text.text(), "a=1") << "no leading space on an empty buffer";
}

TEST(TextBufferTest, CutsAtCapacityAndSaysSo) {
  char storage[8];
  common::TextBuffer text(storage, sizeof storage);
  text.append("abcdef");
  EXPECT_FALSE(text.hasOverflowed());
  text.appendUnsigned(12345);
  EXPECT_STREQ(text.text(), "abcdef1");
  EXPECT_EQ(text.length(), 7);
  EXPECT_TRUE(text.hasOverflowed());
  text.clear();
  EXPECT_FALSE(text.hasOverflowed());
  EXPECT_EQ(text.length(), 0);
}

TEST(TextBufferTest, FormatsDecimalsWithRounding) {
  struct Case {
    float value;
    uint8_t decimals;
    const char* text;
  };
  const Case cases[] = {
      {7.0f, 2, "7.00"},       {-0.004f, 2, "0.00"},    {-0.005f, 2, "-0.01"},
      {12.3456f, 3, "12.346"}, {1e9f, 0, "1000000000"}, {3e9f, 0, "nan"},
      {0.5f, 0, "1"},          {-2.25f, 1, "-2.3"},     {1.0f, 7, "1.0000"},
  };
  for (const Case& c : cases) {
    char storage[24];
    common::TextBuffer text(storage, sizeof storage);
    text.appendDecimal(c.value, c.decimals);
    EXPECT_STREQ(text.text(), c.text) << c.value;
  }
  char storage[8];
  common::TextBuffer text(storage, sizeof storage);
  text.appendDecimal(__builtin_nanf(""), 1);
  EXPECT_STREQ(text.text(), "nan");
}

}  // namespace
