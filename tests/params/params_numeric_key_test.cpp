// params::NumericKey, the one wrapper over numeric keys (atlas sweeps, fit, viewer sliders):
// lookup with its reasons, get/set against the members, the integer rule, and the search
// bounds against the ranges written in the key table.
#include <cmath>

#include <gtest/gtest.h>

#include "gaitscope/params/numeric_key.h"

using namespace gaitscope::params;

namespace {

TEST(NumericKey, AllIsEveryNumberAndIntegerKeyInTableOrder) {
  std::vector<std::string_view> expected;
  for (const ConfigKey& key : configKeys())
    if (key.kind == KeyKind::Number || key.kind == KeyKind::Integer)
      expected.push_back(key.path);
  std::vector<std::string_view> listed;
  for (const NumericKey& key : NumericKey::all())
    listed.push_back(key.path());
  EXPECT_EQ(listed, expected);
  EXPECT_GT(listed.size(), 10u);
}

TEST(NumericKey, GetAndSetReadAndWriteTheMember) {
  GaitParameters parameters;
  const NumericKey c2 = NumericKey::at("lean.c2");
  EXPECT_EQ(c2.get(parameters), parameters.lean.c2DegPerS2);
  c2.set(parameters, -432.5);
  EXPECT_EQ(parameters.lean.c2DegPerS2, -432.5);
  EXPECT_EQ(c2.get(parameters), -432.5);
  EXPECT_FALSE(c2.integer());
  EXPECT_EQ(c2.unit(), "degrees per second²");

  const NumericKey cycles = NumericKey::at("cycles");
  EXPECT_TRUE(cycles.integer());
  cycles.set(parameters, 7.0);
  EXPECT_EQ(parameters.cycles, 7);
  EXPECT_EQ(cycles.get(parameters), 7.0);
  EXPECT_THROW(cycles.set(parameters, 2.5), std::invalid_argument); // integers only
  EXPECT_THROW(cycles.set(parameters, 3e9), std::invalid_argument); // beyond int
  EXPECT_EQ(parameters.cycles, 7);
}

TEST(NumericKey, AnUnknownPathIsRefusedWithTheClosestKey) {
  try {
    NumericKey::at("theta_maxdeg");
    FAIL() << "no error";
  } catch (const NumericKeyError& e) {
    EXPECT_EQ(e.reason(), NumericKeyError::Reason::Unknown);
    EXPECT_EQ(e.path(), "theta_maxdeg");
    EXPECT_EQ(e.suggestion(), "theta_max_deg");
    EXPECT_EQ(e.key(), nullptr);
    EXPECT_STREQ(e.what(), "\"theta_maxdeg\" is not a configuration key; did you mean "
                           "\"theta_max_deg\"?");
  }
}

TEST(NumericKey, AKeyOfAnotherKindIsRefusedNamingItsValues) {
  for (const char* path : {"direction", "solver", "reverse_at_cycle"}) {
    try {
      NumericKey::at(path);
      ADD_FAILURE() << path << ": no error";
    } catch (const NumericKeyError& e) {
      EXPECT_EQ(e.reason(), NumericKeyError::Reason::NotNumeric) << path;
      ASSERT_NE(e.key(), nullptr);
      EXPECT_EQ(e.key(), findConfigKey(path));
      EXPECT_NE(std::string(e.what()).find(describeAllowed(*e.key())), std::string::npos)
          << e.what();
    }
  }
  EXPECT_THROW(NumericKey(*findConfigKey("direction")), NumericKeyError);
}

TEST(NumericKey, BoundsAreTheClosedRangeWithOpenEndsMovedInside) {
  for (const NumericKey& key : NumericKey::all()) {
    const ConfigKey& row = key.key();
    const auto bounds = key.bounds();
    ASSERT_EQ(bounds.has_value(), row.minimum && row.maximum) << key.path();
    if (!bounds)
      continue;
    EXPECT_LE(bounds->lower, bounds->upper) << key.path();
    EXPECT_TRUE(inRange(row, bounds->lower)) << key.path();
    EXPECT_TRUE(inRange(row, bounds->upper)) << key.path();
    // The next value outside is not allowed: the bounds are the extremes.
    const double below =
        key.integer() ? bounds->lower - 1 : std::nextafter(bounds->lower, -HUGE_VAL);
    const double above =
        key.integer() ? bounds->upper + 1 : std::nextafter(bounds->upper, HUGE_VAL);
    EXPECT_FALSE(inRange(row, below)) << key.path();
    EXPECT_FALSE(inRange(row, above)) << key.path();
    EXPECT_EQ(key.fixed(), *row.minimum == *row.maximum) << key.path();
  }
  // step_length: 0 < value ≤ 6 metres.
  const auto step = NumericKey::at("step_length").bounds();
  ASSERT_TRUE(step);
  EXPECT_EQ(step->lower, std::nextafter(0.0, 1.0));
  EXPECT_EQ(step->upper, 6.0);
  EXPECT_TRUE(NumericKey::at("lean.c0_deg").fixed());
}

TEST(NumericKey, BoundsWithinCutAPreferredIntervalToTheAllowedOne) {
  const NumericKey theta = NumericKey::at("theta_max_deg"); // 0 < value ≤ 80
  const NumericBounds inside = theta.boundsWithin({5.0, 60.0});
  EXPECT_EQ(inside.lower, 5.0);
  EXPECT_EQ(inside.upper, 60.0);
  const NumericBounds cut = theta.boundsWithin({-10.0, 100.0});
  EXPECT_EQ(cut.lower, std::nextafter(0.0, 1.0));
  EXPECT_EQ(cut.upper, 80.0);
  const NumericBounds outside = theta.boundsWithin({90.0, 120.0});
  EXPECT_EQ(outside.lower, 80.0);
  EXPECT_EQ(outside.upper, 80.0);
}

} // namespace
