// Parameter declaration, checking, coercion and text parsing.
#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/spec.hpp"

using namespace perspecta;

TEST(Params, RangeAndChoicesAreCheckedInWords) {
  Spec s;
  double theta = 0;
  std::string mode;
  s.param(theta, "theta_deg", "half-width", 7.5).range(0, 90);
  s.param(mode, "mode", "how", "a").choices({"a", "b"});
  EXPECT_EQ(theta, 7.5);   // the member holds the default from setup on
  EXPECT_EQ(s.find_param("theta_deg")->check(ParamValue(91.0)), "91 is above the maximum 90 (range 0 .. 90)");
  EXPECT_EQ(s.find_param("theta_deg")->check(ParamValue(-1.0)), "-1 is below the minimum 0 (range 0 .. 90)");
  EXPECT_EQ(s.find_param("theta_deg")->check(ParamValue(45.0)), "");
  EXPECT_EQ(s.find_param("mode")->check(ParamValue(std::string("c"))), "'c' is not one of: a, b");
}

TEST(Params, IntegersCoerceToRealsButNotTheOtherWay) {
  Spec s;
  double d = 0;
  int i = 0;
  s.param(d, "d", "", 1.0);
  s.param(i, "i", "", 1);
  auto v = s.find_param("d")->coerce(ParamValue(std::int64_t(3)));
  ASSERT_TRUE(v);
  EXPECT_EQ(std::get<double>(*v), 3.0);
  EXPECT_FALSE(s.find_param("i")->coerce(ParamValue(2.5)));
  EXPECT_TRUE(s.find_param("i")->coerce(ParamValue(2.0)));
  s.find_param("i")->assign(ParamValue(std::int64_t(12)));
  EXPECT_EQ(i, 12);
}

TEST(Params, ListSizeAndElementRanges) {
  Spec s;
  std::vector<double> rect;
  s.param(rect, "rect", "box", {}).size(4).range(0, 640);
  EXPECT_EQ(s.find_param("rect")->check(ParamValue(std::vector<double>{1, 2, 3})),
            "expected a list of 4 numbers, got 3");
  EXPECT_EQ(s.find_param("rect")->check(ParamValue(std::vector<double>{1, 2, 3, 700})),
            "element 3: 700 is above the maximum 640 (range 0 .. 640)");
}

TEST(Params, ParseTextForEveryType) {
  Spec s;
  bool b = false;
  int i = 0;
  double d = 0;
  std::string str;
  std::vector<double> l;
  s.param(b, "b", "", false);
  s.param(i, "i", "", 0);
  s.param(d, "d", "", 0.0);
  s.param(str, "s", "", "");
  s.param(l, "l", "", {});
  std::string err;
  EXPECT_EQ(std::get<bool>(*parse_param_text(*s.find_param("b"), "true", &err)), true);
  EXPECT_EQ(std::get<std::int64_t>(*parse_param_text(*s.find_param("i"), " 42 ", &err)), 42);
  EXPECT_EQ(std::get<double>(*parse_param_text(*s.find_param("d"), "2.5", &err)), 2.5);
  EXPECT_EQ(std::get<std::string>(*parse_param_text(*s.find_param("s"), "\"x y\"", &err)), "x y");
  EXPECT_EQ(std::get<std::vector<double>>(*parse_param_text(*s.find_param("l"), "[1, 2.5]", &err)),
            (std::vector<double>{1, 2.5}));
  EXPECT_FALSE(parse_param_text(*s.find_param("i"), "4.5", &err));
  EXPECT_EQ(err, "expected an integer, got '4.5'");
  EXPECT_FALSE(parse_param_text(*s.find_param("b"), "maybe", &err));
  EXPECT_EQ(err, "expected true or false, got 'maybe'");
}

TEST(Spec, DuplicatePortsAndParametersAreRejected) {
  Spec s;
  int a = 0, b = 0;
  s.param(a, "x", "", 1);
  EXPECT_THROW(s.param(b, "x", "", 2), RuntimeFailure);
  s.output<AnyMessage>("out");
  EXPECT_THROW(s.output<AnyMessage>("out"), RuntimeFailure);
}

TEST(Params, ListOfFixedSizeOrEmpty) {
  Spec s;
  std::vector<double> rect;
  s.param(rect, "init_rect", "box", {}).size_or_empty(4);
  EXPECT_EQ(s.find_param("init_rect")->check(ParamValue(std::vector<double>{})), "");
  EXPECT_EQ(s.find_param("init_rect")->check(ParamValue(std::vector<double>{1, 2, 3, 4})), "");
  EXPECT_EQ(s.find_param("init_rect")->check(ParamValue(std::vector<double>{1, 2, 3})),
            "expected a list of 4 numbers (or []), got 3");
}
