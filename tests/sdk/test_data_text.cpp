// perspecta/data_text.hpp: UTF-8 checks and quoting of data-file text for error messages.
#include <gtest/gtest.h>

#include <string>

#include "perspecta/data_text.hpp"

using perspecta::invalid_utf8_at;
using perspecta::quoted_text;

TEST(DataText, Utf8CheckAndQuoting) {
  EXPECT_FALSE(invalid_utf8_at("plain ascii"));
  EXPECT_FALSE(invalid_utf8_at("gr\xc3\xbc\xc3\x9f \xe2\x82\xac \xf0\x9f\x98\x80"));
  EXPECT_EQ(invalid_utf8_at("ab\xff"), 2u);
  EXPECT_EQ(invalid_utf8_at("a\xc0\xaf"), 1u);          // overlong '/'
  EXPECT_EQ(invalid_utf8_at("\xed\xa0\x80"), 0u);       // surrogate
  EXPECT_EQ(invalid_utf8_at("\xf4\x90\x80\x80"), 0u);   // above U+10FFFF
  EXPECT_EQ(invalid_utf8_at("ok\xe2\x82"), 2u);         // cut sequence
  EXPECT_EQ(quoted_text("a\tb\xff"), "'a\\x09b\\xFF'");
  EXPECT_EQ(quoted_text(std::string(100, 'x'), 3), "'xxx...'");
}
