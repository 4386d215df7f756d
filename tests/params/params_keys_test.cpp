// The key table: every row reads and writes its own member, defaults come from the struct,
// ranges accept their bounds and reject the next value past them, numbers print exactly.
#include <cmath>
#include <limits>
#include <set>

#include <gtest/gtest.h>

#include "gaitscope/params/keys.h"
#include "gaitscope/params/parameters.h"

using namespace gaitscope::params;

using namespace gaitscope;

namespace {

/// Each key's member, written out independently of the table.
struct MemberCase {
  const char* path;
  double (*read)(const GaitParameters&);
};

const std::vector<MemberCase>& numericMembers() {
  using P = const GaitParameters&;
  static const std::vector<MemberCase> cases = {
      {"upper_leg_length", [](P p) { return p.upperLegLength; }},
      {"lower_leg_length", [](P p) { return p.lowerLegLength; }},
      {"theta_max_deg", [](P p) { return p.thetaMaxDeg; }},
      {"step_length", [](P p) { return p.stepLength; }},
      {"lean.c0_deg", [](P p) { return p.lean.c0Deg; }},
      {"lean.c1", [](P p) { return p.lean.c1DegPerS; }},
      {"lean.c2", [](P p) { return p.lean.c2DegPerS2; }},
      {"dt", [](P p) { return p.timeStep; }},
      {"steps_per_state", [](P p) { return double(p.stepsPerState); }},
      {"singular_threshold", [](P p) { return p.singularThreshold; }},
      {"swing_dtheta_deg", [](P p) { return p.swingDthetaDeg; }},
      {"swing_dzeta_deg", [](P p) { return p.swingDzetaDeg; }},
      {"cycles", [](P p) { return double(p.cycles); }},
      {"turn_frames", [](P p) { return double(p.turnFrames); }},
      {"body.hip_width", [](P p) { return p.body.hipWidth; }},
      {"body.torso_length", [](P p) { return p.body.torsoLength; }},
      {"body.torso_width", [](P p) { return p.body.torsoWidth; }},
      {"body.torso_depth", [](P p) { return p.body.torsoDepth; }},
      {"body.shoulder_width", [](P p) { return p.body.shoulderWidth; }},
      {"body.arm_length", [](P p) { return p.body.armLength; }},
      {"body.neck_length", [](P p) { return p.body.neckLength; }},
      {"body.head_radius", [](P p) { return p.body.headRadius; }},
      {"body.arm_swing", [](P p) { return p.body.armSwingGain; }},
  };
  return cases;
}

const ConfigKey& key(std::string_view path) {
  const ConfigKey* found = findConfigKey(path);
  if (!found)
    throw std::runtime_error("no key " + std::string(path));
  return *found;
}

/// A value of the key's kind that differs from its default (set() does not check ranges).
KeyValue otherValue(const ConfigKey& k) {
  switch (k.kind) {
  case KeyKind::Number:
    return std::get<double>(defaultValue(k)) + 0.125;
  case KeyKind::Integer:
    return std::get<int>(defaultValue(k)) + 1;
  case KeyKind::NullableInteger:
    return std::optional<int>(2);
  case KeyKind::Word:
    return std::string(k.choices.back());
  }
  return {};
}

} // namespace

TEST(Keys, PathsAreUniqueAndFindable) {
  std::set<std::string_view> paths;
  for (const ConfigKey& k : configKeys()) {
    EXPECT_TRUE(paths.insert(k.path).second) << k.path;
    EXPECT_EQ(findConfigKey(k.path), &k);
    EXPECT_FALSE(k.meaning.empty()) << k.path;
    EXPECT_EQ(k.kind == KeyKind::Word, !k.choices.empty()) << k.path;
  }
  EXPECT_EQ(paths.size(), 38u); // 27 shared and seed keys, 11 of the extended model
  EXPECT_EQ(findConfigKey("lean"), nullptr);
  EXPECT_EQ(findConfigKey("lean.c3"), nullptr);
}

TEST(Keys, EveryNumericKeyReadsAndWritesItsOwnMember) {
  for (const MemberCase& member : numericMembers()) {
    const ConfigKey& k = key(member.path);
    GaitParameters parameters;
    EXPECT_EQ(numericValue(k, parameters), member.read(parameters)) << member.path;
    const double changed = member.read(parameters) + (k.kind == KeyKind::Integer ? 1.0 : 0.125);
    setNumericValue(k, parameters, changed);
    EXPECT_EQ(member.read(parameters), changed) << member.path;
    EXPECT_EQ(numericValue(k, parameters), changed) << member.path;
  }
}

TEST(Keys, SettingOneKeyChangesNoOtherKey) {
  for (const ConfigKey& k : configKeys()) {
    GaitParameters parameters;
    const KeyValue value = otherValue(k);
    // A word key with one word (`model` while the seed is the only model) has no other value:
    // setting it to that word must still leave every other key alone.
    if (k.kind != KeyKind::Word || k.choices.size() > 1) {
      ASSERT_NE(value, defaultValue(k)) << k.path;
    }
    k.set(parameters, value);
    EXPECT_EQ(k.get(parameters), value) << k.path;
    for (const ConfigKey& other : configKeys()) {
      if (&other != &k) {
        EXPECT_EQ(other.get(parameters), defaultValue(other))
            << k.path << " changed " << other.path;
      }
    }
  }
}

TEST(Keys, DefaultsAreTheStructsInitialisersAndInRange) {
  const GaitParameters defaults;
  for (const MemberCase& member : numericMembers())
    EXPECT_EQ(numericValue(key(member.path), defaults), member.read(defaults)) << member.path;
  EXPECT_EQ(defaultValue(key("direction")), KeyValue(std::string("right")));
  EXPECT_EQ(defaultValue(key("solver")), KeyValue(std::string("corrected")));
  EXPECT_EQ(defaultValue(key("reverse_at_cycle")), KeyValue(std::optional<int>()));
  for (const ConfigKey& k : configKeys())
    EXPECT_FALSE(checkRange(k, defaults)) << k.path;
}

TEST(Keys, WordsMapToTheirEnumValues) {
  GaitParameters parameters;
  key("direction").set(parameters, std::string("left"));
  EXPECT_EQ(parameters.direction, WalkDirection::Left);
  key("solver").set(parameters, std::string("paper"));
  EXPECT_EQ(parameters.solver, SolverMode::Paper);
  EXPECT_EQ(key("solver").get(parameters), KeyValue(std::string("paper")));
  EXPECT_THROW(key("direction").set(parameters, std::string("up")), std::invalid_argument);
}

TEST(Keys, WrongKindsAreRefused) {
  GaitParameters parameters;
  EXPECT_THROW(key("dt").set(parameters, 3), std::invalid_argument);
  EXPECT_THROW(key("cycles").set(parameters, 3.0), std::invalid_argument);
  EXPECT_THROW(setNumericValue(key("cycles"), parameters, 2.5), std::invalid_argument);
  EXPECT_THROW(setNumericValue(key("cycles"), parameters, 3e9), std::invalid_argument);
  EXPECT_THROW(setNumericValue(key("direction"), parameters, 1.0), std::invalid_argument);
  EXPECT_THROW(numericValue(key("reverse_at_cycle"), parameters), std::invalid_argument);
  EXPECT_EQ(parameters.cycles, 3);
}

// Each bound is accepted or rejected exactly as declared, and so is the next double (or
// integer) past it.
TEST(Keys, RangesAcceptTheirBoundsAndRejectTheNextValuePast) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const ConfigKey& k : configKeys()) {
    if (k.kind == KeyKind::Word)
      continue;
    const bool integral = k.kind != KeyKind::Number;
    if (k.minimum) {
      const double below = integral ? *k.minimum - 1 : std::nextafter(*k.minimum, -inf);
      EXPECT_EQ(inRange(k, *k.minimum), !k.minimumExclusive) << k.path;
      EXPECT_FALSE(inRange(k, below)) << k.path;
    }
    if (k.maximum) {
      const double above = integral ? *k.maximum + 1 : std::nextafter(*k.maximum, inf);
      EXPECT_EQ(inRange(k, *k.maximum), !k.maximumExclusive) << k.path;
      EXPECT_FALSE(inRange(k, above)) << k.path;
    }
    EXPECT_FALSE(inRange(k, std::nan(""))) << k.path;
  }
}

TEST(Keys, CheckRangeNamesTheKeyTheExactValueAndWhatIsAllowed) {
  GaitParameters parameters;
  parameters.cycles = 1000001;
  const auto issue = checkRange(key("cycles"), parameters);
  ASSERT_TRUE(issue);
  EXPECT_EQ(issue->message(), "cycles = 1000001: out of range (allowed: integer 1 … 1000000)");
  parameters.timeStep = 0.0;
  EXPECT_EQ(checkRange(key("dt"), parameters)->allowed, "0 < value ≤ 1 seconds");
  parameters.lean.c1DegPerS = std::nan("");
  EXPECT_EQ(checkRange(key("lean.c1"), parameters)->reason, "not a finite number");
  EXPECT_EQ(describeAllowed(key("direction")), "\"right\" or \"left\"");
  EXPECT_EQ(describeAllowed(key("reverse_at_cycle")), "integer ≥ 1, or null");
  EXPECT_EQ(describeAllowed(key("lean.c0_deg")).rfind("exactly 90 degrees", 0), 0u);
}

TEST(Keys, NumbersPrintExactly) {
  EXPECT_EQ(formatNumber(1000001), "1000001");
  EXPECT_EQ(formatNumber(-2147483649.0), "-2147483649");
  EXPECT_EQ(formatNumber(-100000), "-100000");
  EXPECT_EQ(formatNumber(0.65), "0.65");
  EXPECT_EQ(formatNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(formatNumber(1e20), "1e+20");
  EXPECT_EQ(formatNumber(1e-7), "1e-07");
  EXPECT_EQ(formatValue(KeyValue(std::optional<int>())), "null");
  EXPECT_EQ(formatValue(KeyValue(2147483647)), "2147483647");
}
