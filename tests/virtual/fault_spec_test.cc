// The fault text every virtual peer takes (virtual/fault_spec.h), on a small grammar of its own:
// the split into kind, time and argument, and each refusal with the text it names.
#include "virtual/fault_spec.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace testbed::virtual_peer {
namespace {

using ::testing::HasSubstr;

constexpr FaultKindName kKinds[] = {{"drop", true}, {"silence", false}};
constexpr FaultGrammar kGrammar{kKinds, "KIND@SECONDS[:ARG] (e.g. drop@2:50)", "packets"};

// The message parse_fault_spec throws for `text` (empty when it does not throw).
std::string refusal(const std::string& text, FaultTime time = FaultTime::required) {
  try {
    parse_fault_spec(text, kGrammar, time);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(FaultSpec, SplitsKindTimeAndArgument) {
  const FaultSpec drop = parse_fault_spec("drop@2.5:50", kGrammar);
  EXPECT_EQ(drop.kind, 0u);
  EXPECT_DOUBLE_EQ(drop.at_s, 2.5);
  EXPECT_DOUBLE_EQ(drop.argument, 50.0);

  const FaultSpec silence = parse_fault_spec("silence@0", kGrammar);
  EXPECT_EQ(silence.kind, 1u);
  EXPECT_DOUBLE_EQ(silence.at_s, 0.0);
  EXPECT_DOUBLE_EQ(silence.argument, 0.0);
}

TEST(FaultSpec, TakesNoTimeWhereTheTimeIsForbidden) {
  const FaultSpec drop = parse_fault_spec("drop:3", kGrammar, FaultTime::forbidden);
  EXPECT_EQ(drop.kind, 0u);
  EXPECT_DOUBLE_EQ(drop.at_s, 0.0);
  EXPECT_DOUBLE_EQ(drop.argument, 3.0);
  EXPECT_EQ(refusal("drop@1:3", FaultTime::forbidden),
            "fault 'drop@1:3': no @time in a control file");
}

TEST(FaultSpec, RefusesAnUnknownKindListingTheAcceptedOnes) {
  EXPECT_EQ(refusal("melt@2"), "fault 'melt@2': no fault 'melt' (drop, silence)");
  EXPECT_EQ(refusal("@2"), "fault '@2': no fault '' (drop, silence)");
}

TEST(FaultSpec, RefusesAMissingTimeWithTheUsage) {
  EXPECT_EQ(refusal("silence"),
            "fault 'silence': give the time, KIND@SECONDS[:ARG] (e.g. drop@2:50)");
  EXPECT_EQ(refusal("drop:50"),
            "fault 'drop:50': give the time, KIND@SECONDS[:ARG] (e.g. drop@2:50)");
}

TEST(FaultSpec, RefusesATimeThatIsNotAFiniteNumberAtLeastZero) {
  for (const std::string time : {"-1", "nan", "inf", "", "2s", "1e999"}) {
    const std::string text = "silence@" + time;
    EXPECT_EQ(refusal(text), "fault '" + text + "': '" + time + "' is not a number >= 0") << text;
  }
}

TEST(FaultSpec, RefusesABadOrMissingArgument) {
  EXPECT_EQ(refusal("drop@1:many"), "fault 'drop@1:many': 'many' is not a number >= 0");
  EXPECT_EQ(refusal("drop@1:-5"), "fault 'drop@1:-5': '-5' is not a number >= 0");
  EXPECT_EQ(refusal("drop@1"), "fault 'drop@1': drop needs :N (packets)");
  EXPECT_THAT(refusal("drop@1:"), HasSubstr("drop needs :N"));
}

}  // namespace
}  // namespace testbed::virtual_peer
