#include "tactex/robot/parameter_list.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace tactex::robot {
namespace {

struct SampleOptions {
  double width = 0.005;
  int samples = 64;
  bool verbose = false;
  std::string policy = "ucb";
  struct Inner {
    double gain = 2.0;
  } inner;

  static const ParameterList<SampleOptions>& parameters() {
    static const ParameterList<SampleOptions> list = [] {
      ParameterList<SampleOptions> built("SampleOptions");
      built
          .real("width", &SampleOptions::width, "m", ValueRange::leftOpen(0.0, 0.05),
                "section width")
          .integer("samples", &SampleOptions::samples, "", ValueRange::atLeast(2),
                   "joint samples per pass")
          .boolean("verbose", &SampleOptions::verbose, "print more")
          .choice("policy", &SampleOptions::policy, {"ucb", "random"}, "acquisition policy")
          .real(
              "gain", [](SampleOptions& o) -> double& { return o.inner.gain; }, "1/s",
              ValueRange::positive(), "feedback gain");
      return built;
    }();
    return list;
  }
};

std::string messageOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const InvalidParameter& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterListTest, DescribesDefaultsUnitsAndRanges) {
  const auto infos = SampleOptions::parameters().describe();
  ASSERT_EQ(infos.size(), 5u);
  EXPECT_EQ(infos[0].name, "width");
  EXPECT_EQ(infos[0].default_text, "0.005");
  EXPECT_EQ(infos[0].range_text, "in (0, 0.05]");
  EXPECT_EQ(infos[0].summary(), "section width [m], in (0, 0.05]");
  EXPECT_EQ(infos[1].default_text, "64");
  EXPECT_EQ(infos[1].range_text, ">= 2");
  EXPECT_EQ(infos[2].default_text, "false");
  EXPECT_EQ(infos[3].range_text, "one of: ucb, random");
  EXPECT_EQ(infos[4].default_text, "2");
}

TEST(ParameterListTest, SetParsesChecksAndStores) {
  SampleOptions options;
  const auto& list = SampleOptions::parameters();
  list.set(options, "width", "0.004");
  list.set(options, "samples", "16");
  list.set(options, "verbose", "true");
  list.set(options, "policy", "random");
  list.set(options, "gain", "3.5");
  EXPECT_DOUBLE_EQ(options.width, 0.004);
  EXPECT_EQ(options.samples, 16);
  EXPECT_TRUE(options.verbose);
  EXPECT_EQ(options.policy, "random");
  EXPECT_DOUBLE_EQ(options.inner.gain, 3.5);
  EXPECT_EQ(list.get(options, "gain"), "3.5");
}

TEST(ParameterListTest, BadValuesNameOwnerParameterValueAndRangeAndChangeNothing) {
  SampleOptions options;
  const auto& list = SampleOptions::parameters();
  EXPECT_EQ(messageOf([&] { list.set(options, "width", "-0.002"); }),
            "SampleOptions.width = -0.002 m, expected in (0, 0.05] m");
  EXPECT_EQ(messageOf([&] { list.set(options, "width", "0.01x"); }),
            "SampleOptions.width = '0.01x', expected a number");
  EXPECT_EQ(messageOf([&] { list.set(options, "samples", "2.5"); }),
            "SampleOptions.samples = '2.5', expected a whole number");
  EXPECT_EQ(messageOf([&] { list.set(options, "samples", "1"); }),
            "SampleOptions.samples = 1, expected >= 2");
  EXPECT_EQ(messageOf([&] { list.set(options, "policy", "greedy"); }),
            "SampleOptions.policy = 'greedy', expected one of: ucb, random");
  EXPECT_EQ(messageOf([&] { list.set(options, "verbose", "yes"); }),
            "SampleOptions.verbose = 'yes', expected true or false");
  EXPECT_EQ(
      messageOf([&] { list.set(options, "depth", "1"); }),
      "SampleOptions: unknown parameter 'depth'; known: width, samples, verbose, policy, gain");
  const SampleOptions defaults;
  EXPECT_EQ(options.width, defaults.width);
  EXPECT_EQ(options.samples, defaults.samples);
  EXPECT_EQ(options.policy, defaults.policy);
}

TEST(ParameterListTest, ValidateReportsTheFirstFieldOutOfRange) {
  SampleOptions options;
  EXPECT_NO_THROW(SampleOptions::parameters().validate(options));
  options.inner.gain = -1.0;
  EXPECT_EQ(messageOf([&] { SampleOptions::parameters().validate(options); }),
            "SampleOptions.gain = -1 1/s, expected > 0 1/s");
  options.width = 0.1;
  EXPECT_EQ(messageOf([&] { SampleOptions::parameters().validate(options); }),
            "SampleOptions.width = 0.1 m, expected in (0, 0.05] m");
}

TEST(ValueRangeTest, RefusesNanAndUnboundedInfinity) {
  EXPECT_FALSE(ValueRange::positive().contains(std::nan("")));
  EXPECT_FALSE(ValueRange::positive().contains(INFINITY));
  EXPECT_FALSE(ValueRange::positive().contains(0.0));
  EXPECT_TRUE(ValueRange::nonNegative().contains(0.0));
  EXPECT_TRUE(ValueRange::closed(0.0, INFINITY).contains(INFINITY));
  EXPECT_FALSE(ValueRange::any().contains(-INFINITY));
  EXPECT_EQ(ValueRange::any().describe(), "any finite value");
  EXPECT_EQ(ValueRange::open(-1.0, 1.0).describe(), "in (-1, 1)");
}

}  // namespace
}  // namespace tactex::robot
