// The normative data: the shipped file against the facts its README states, the loader's
// error messages, where the data is found, and the choice of the reference class.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "gaitscope/analysis/normative.h"
#include "gaitscope/io/data_paths.h"

using namespace gaitscope::analysis;
using namespace gaitscope::io;

using namespace gaitscope;

namespace {

std::filesystem::path shippedFile() {
  return std::filesystem::path(GAITSCOPE_SOURCE_DIR) / "data" / "normative" /
         std::string(kNormativeDataFileName);
}

std::string shippedText() {
  std::ifstream in(shippedFile(), std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The shipped text with its `line`-th line (1-based) replaced.
std::string withLine(int line, const std::string& replacement) {
  std::istringstream in(shippedText());
  std::string out, text;
  for (int n = 1; std::getline(in, text); ++n) {
    out += (n == line ? replacement : text) + "\n";
  }
  return out;
}

std::string lineOf(int line) {
  std::istringstream in(shippedText());
  std::string text;
  for (int n = 1; n <= line; ++n) {
    std::getline(in, text);
  }
  return text;
}

/// The message of the NormativeDataError that parsing `text` throws (fails if none).
std::string parseError(const std::string& text, int expectedLine) {
  std::istringstream in(text);
  try {
    parseNormativeReference(in, "test.csv");
  } catch (const NormativeDataError& e) {
    EXPECT_EQ(e.line(), expectedLine) << e.what();
    EXPECT_EQ(e.source(), "test.csv");
    return e.what();
  }
  ADD_FAILURE() << "no NormativeDataError";
  return {};
}

std::size_t argMax(const std::array<double, kNormativeSamples>& values) {
  return static_cast<std::size_t>(std::max_element(values.begin(), values.end()) - values.begin());
}
std::size_t argMin(const std::array<double, kNormativeSamples>& values) {
  return static_cast<std::size_t>(std::min_element(values.begin(), values.end()) - values.begin());
}

} // namespace

TEST(NormativeData, ShippedFileHasTheFiveClassesTheReadmeDescribes) {
  const NormativeReference reference = loadNormativeReference(shippedFile());
  EXPECT_EQ(reference.classNames(),
            (std::vector<std::string>{"very_slow", "slow", "free", "fast", "very_fast"}));
  for (std::size_t c = 1; c < reference.classes.size(); ++c) {
    EXPECT_GT(reference.classes[c].dimensionlessSpeedMean,
              reference.classes[c - 1].dimensionlessSpeedMean);
  }
  // README: "Free-speed knee flexion peaks at 59.1° at 72 %; hip flexion is lowest (−5.8°)
  // at 52 %", foot off 68/62/59/58/56 % from very slow to very fast.
  const NormativeClass& free = *reference.find("free");
  const auto& knee = free.curve(NormativeQuantity::KneeFlexion).meanDeg;
  EXPECT_EQ(2 * argMax(knee), 72u);
  EXPECT_NEAR(knee[argMax(knee)], 59.1, 0.05);
  const auto& hip = free.curve(NormativeQuantity::HipFlexion).meanDeg;
  EXPECT_EQ(2 * argMin(hip), 52u);
  EXPECT_NEAR(hip[argMin(hip)], -5.8, 0.05);
  const double footOff[] = {68, 62, 59, 58, 56};
  for (std::size_t c = 0; c < 5; ++c) {
    EXPECT_EQ(reference.classes[c].footOffPercent, footOff[c]);
  }
  // The thigh angle is hip flexion − pelvic tilt, sample by sample.
  const auto thigh = free.thighAngleMeanDeg();
  const auto& tilt = free.curve(NormativeQuantity::PelvicTilt).meanDeg;
  for (std::size_t k = 0; k < kNormativeSamples; ++k) {
    EXPECT_EQ(thigh[k], hip[k] - tilt[k]);
  }
  EXPECT_EQ(&free.thighAngleSdStandInDeg(), &free.curve(NormativeQuantity::HipFlexion).sdDeg);
}

TEST(NormativeData, FirstRowIsReadFieldByField) {
  // Line 2 of the file, parsed here by hand.
  std::istringstream row(lineOf(2));
  std::vector<std::string> cells;
  for (std::string cell; std::getline(row, cell, ',');) {
    cells.push_back(cell);
  }
  ASSERT_EQ(cells.size(), 13u);
  // Keep the reference alive: a reference into a temporary's vector dangles (ASan found it).
  const NormativeReference reference = loadNormativeReference(shippedFile());
  const NormativeClass& first = reference.classes.front();
  EXPECT_EQ(first.name, cells[0]);
  EXPECT_EQ(first.subjects, std::stoi(cells[1]));
  EXPECT_EQ(first.dimensionlessSpeedMean, std::stod(cells[2]));
  EXPECT_EQ(first.dimensionlessSpeedSd, std::stod(cells[3]));
  for (std::size_t q = 0; q < kNormativeQuantityCount; ++q) {
    EXPECT_EQ(first.curves[q].meanDeg[0], std::stod(cells[5 + 2 * q]));
    EXPECT_EQ(first.curves[q].sdDeg[0], std::stod(cells[6 + 2 * q]));
  }
}

TEST(NormativeData, CrlfLineEndsAndColumnOrderDoNotMatter) {
  // Swap the first two columns everywhere and end lines with CR LF.
  std::istringstream in(shippedText());
  std::string swapped;
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find(',');
    const auto second = line.find(',', first + 1);
    swapped += line.substr(first + 1, second - first - 1) + "," + line.substr(0, first) +
               line.substr(second) + "\r\n";
  }
  std::istringstream swappedIn(swapped);
  const NormativeReference reordered = parseNormativeReference(swappedIn, "swapped");
  const NormativeReference original = loadNormativeReference(shippedFile());
  ASSERT_EQ(reordered.classes.size(), original.classes.size());
  for (std::size_t c = 0; c < original.classes.size(); ++c) {
    EXPECT_EQ(reordered.classes[c].name, original.classes[c].name);
    EXPECT_EQ(reordered.classes[c].subjects, original.classes[c].subjects);
    EXPECT_EQ(reordered.classes[c].curves[2].meanDeg, original.classes[c].curves[2].meanDeg);
  }
}

TEST(NormativeDataErrors, NameTheFileTheLineAndWhatIsWrong) {
  const std::string header = lineOf(1);
  EXPECT_NE(parseError("", 0).find("test.csv: empty input"), std::string::npos);
  EXPECT_NE(parseError(header + "\n", 1).find("test.csv:1: no data rows"), std::string::npos);

  std::string noKnee = header;
  noKnee.replace(noKnee.find("knee_flexion_sd_deg"), 19, "knee_sd");
  EXPECT_NE(parseError(withLine(1, noKnee), 1).find("missing column 'knee_flexion_sd_deg'"),
            std::string::npos);

  std::string row = lineOf(5); // very_slow, cycle_percent 6
  std::string bad = row;
  bad.replace(bad.rfind(','), std::string::npos, ",abc");
  EXPECT_NE(
      parseError(withLine(5, bad), 5)
          .find("test.csv:5: column 'ankle_dorsiflexion_sd_deg': 'abc' is not a finite number"),
      std::string::npos);

  bad = row;
  bad.replace(bad.find(",6,"), 3, ",8,");
  EXPECT_NE(parseError(withLine(5, bad), 5).find("column 'cycle_percent': 8, expected 6"),
            std::string::npos);

  EXPECT_NE(parseError(withLine(5, row + ",1"), 5).find("14 fields, the header has 13"),
            std::string::npos);

  bad = row;
  bad.replace(bad.rfind(','), std::string::npos, ",-1");
  EXPECT_NE(parseError(withLine(5, bad), 5).find("is negative"), std::string::npos);

  bad = row;
  bad.replace(0, bad.find(','), "very_slow,78"); // subjects 78 instead of 77, same class
  bad.erase(bad.find(",77,"), 3);
  EXPECT_NE(parseError(withLine(5, bad), 5).find("column 'subjects': 78 differs"),
            std::string::npos);

  // Drop line 52 (very_slow at 100 %): the class is short, reported where "slow" begins.
  std::string shortClass = withLine(52, "");
  EXPECT_NE(
      parseError(shortClass, 53).find("class 'very_slow' has 50 rows from line 2, expected 51"),
      std::string::npos);

  // A class that comes back after another one.
  std::istringstream in(shippedText());
  std::string repeated;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  for (std::size_t i = 0; i < 1 + 2 * 51; ++i) {
    repeated += lines[i] + "\n";
  }
  for (std::size_t i = 1; i <= 51; ++i) {
    repeated += lines[i] + "\n";
  }
  EXPECT_NE(
      parseError(repeated, 104).find("class 'very_slow' appears again (its rows start at line 2"),
      std::string::npos);

  try {
    loadNormativeReference("/nonexistent/normative.csv");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const NormativeDataError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/normative.csv: cannot open the normative data file");
  }
}

TEST(NormativeDataDirectory, FoundInTheSourceTreeAndOverriddenByTheEnvironment) {
  ::unsetenv("GAITSCOPE_DATA_DIR");
  const auto found = findNormativeDataDirectory();
  ASSERT_TRUE(found.has_value());
  EXPECT_TRUE(std::filesystem::equivalent(*found, shippedFile().parent_path()));
  EXPECT_EQ(loadDefaultNormativeReference().classes.size(), 5u);

  const auto elsewhere = std::filesystem::temp_directory_path() / "gaitscope-normative-test";
  std::filesystem::create_directories(elsewhere / "normative");
  std::filesystem::copy_file(shippedFile(),
                             elsewhere / "normative" / std::string(kNormativeDataFileName),
                             std::filesystem::copy_options::overwrite_existing);
  ::setenv("GAITSCOPE_DATA_DIR", elsewhere.c_str(), 1);
  EXPECT_EQ(normativeDataDirectoryCandidates().front(), elsewhere / "normative");
  EXPECT_EQ(findNormativeDataDirectory(), elsewhere / "normative");
  std::filesystem::remove_all(elsewhere);
  ::unsetenv("GAITSCOPE_DATA_DIR");
}

TEST(ReferenceClass, BoundariesAreTheMidpointsBetweenNeighbouringClasses) {
  const NormativeReference reference = loadNormativeReference(shippedFile());
  const auto& classes = reference.classes;
  for (std::size_t c = 0; c + 1 < classes.size(); ++c) {
    const double slower = classes[c].dimensionlessSpeedMean;
    const double faster = classes[c + 1].dimensionlessSpeedMean;
    const double midpoint = (slower + faster) / 2.0;
    const double below = std::nextafter(midpoint, -1.0);
    const double above = std::nextafter(midpoint, 2.0);
    EXPECT_EQ(nearestReferenceClass(reference, below).name, classes[c].name) << below;
    EXPECT_EQ(nearestReferenceClass(reference, midpoint).name, classes[c + 1].name) << midpoint;
    EXPECT_EQ(nearestReferenceClass(reference, above).name, classes[c + 1].name) << above;
    EXPECT_EQ(nearestReferenceClass(reference, slower).name, classes[c].name);
  }
  EXPECT_EQ(nearestReferenceClass(reference, 0.0).name, "very_slow");
  EXPECT_EQ(nearestReferenceClass(reference, 5.0).name, "very_fast");
  EXPECT_THROW(nearestReferenceClass(reference, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

TEST(ReferenceClass, EachClassSpeedBandHoldsExactlyTheSpeedsAssignedToIt) {
  const NormativeReference reference = loadNormativeReference(shippedFile());
  const auto& classes = reference.classes;
  // Band edges from the data's means, independently of referenceSpeedBand's neighbour search.
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const SpeedBand band = referenceSpeedBand(reference, classes[c]);
    const double mean = classes[c].dimensionlessSpeedMean;
    const double lower = c == 0 ? -std::numeric_limits<double>::infinity()
                                : (classes[c - 1].dimensionlessSpeedMean + mean) / 2.0;
    const double upper = c + 1 == classes.size()
                             ? std::numeric_limits<double>::infinity()
                             : (mean + classes[c + 1].dimensionlessSpeedMean) / 2.0;
    EXPECT_EQ(band.lower, lower) << classes[c].name;
    EXPECT_EQ(band.upper, upper) << classes[c].name;
    for (const double speed : {band.lower, std::nextafter(band.upper, 0.0), mean}) {
      if (!std::isfinite(speed))
        continue;
      EXPECT_TRUE(band.contains(speed)) << classes[c].name << " " << speed;
      EXPECT_EQ(nearestReferenceClass(reference, speed).name, classes[c].name) << speed;
    }
    EXPECT_FALSE(band.contains(band.upper)) << "the boundary belongs to the faster class";
    if (std::isfinite(band.lower)) {
      EXPECT_FALSE(band.contains(std::nextafter(band.lower, -1.0)));
    }
  }
}

TEST(ReferenceClass, ANameOverridesTheSpeedAndAnUnknownNameListsTheClasses) {
  const NormativeReference reference = loadNormativeReference(shippedFile());
  EXPECT_EQ(chooseReferenceClass(reference, 0.1, "fast").name, "fast");
  EXPECT_EQ(chooseReferenceClass(reference, 0.43, "").name, "free");
  try {
    chooseReferenceClass(reference, 0.43, "brisk");
    ADD_FAILURE() << "no error for an unknown class";
  } catch (const UnknownReferenceClassError& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown reference class 'brisk' (allowed: very_slow, slow, free, fast, very_fast)");
    EXPECT_EQ(e.name(), "brisk");
    EXPECT_EQ(e.known(), reference.classNames());
  }
}

TEST(ReferenceClass, DimensionlessSpeedDividesBySqrtOfGTimesLegLength) {
  EXPECT_DOUBLE_EQ(dimensionlessSpeed(2.0, 0.5), 2.0 / std::sqrt(9.81 * 0.5));
  // The default walk: 2 × 0.65 m per 6 × 18 × 0.01 s, legs 0.46 + 0.45 m.
  const double speed = 1.3 / 1.08;
  const NormativeReference reference = loadNormativeReference(shippedFile());
  EXPECT_EQ(nearestReferenceClass(reference, dimensionlessSpeed(speed, 0.91)).name, "free");
}
