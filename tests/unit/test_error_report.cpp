// The error handler's rewrite of PETSc's type errors: it must name the key, or stay silent.

#include <gtest/gtest.h>

#include "core/error_report.hpp"

namespace {

using mpsflume::explain_option_type_error;
using mpsflume::split_options_text;

TEST(ErrorReport, SplitsOptionsTextIntoKeysAndValues) {
  // A negative number is a value; a flag has none.
  const auto opts = split_options_text("-d0 -0.01 -output_overwrite -case tank -gauge_x 0.5,1.0");
  ASSERT_EQ(opts.size(), 4u);
  EXPECT_EQ(opts[0].first, "d0");
  EXPECT_EQ(opts[0].second, "-0.01");
  EXPECT_EQ(opts[1].first, "output_overwrite");
  EXPECT_EQ(opts[1].second, "");
  EXPECT_EQ(opts[3].second, "0.5,1.0");
}

TEST(ErrorReport, NamesTheKeyOfANonNumericReal) {
  const auto opts = split_options_text("-case tank -d0 abc -end_time 1");
  EXPECT_EQ(explain_option_type_error("Input string abc has no numeric value", opts),
            "Option -d0 = abc has the wrong type: allowed a real number (e.g. 0.01, 1e-3)");
}

TEST(ErrorReport, NamesTheKeyOfABadIntegerBoolAndArrayEntry) {
  const auto opts = split_options_text("-max_steps 1.5 -wall_reflection maybe -gauge_x 0.5,x");
  EXPECT_NE(explain_option_type_error("Input string 1.5 has no integer value (do not include . in it)", opts)
                .find("-max_steps = 1.5 has the wrong type: allowed an integer"),
            std::string::npos);
  EXPECT_NE(explain_option_type_error("Unknown logical value: maybe", opts).find("-wall_reflection = maybe"),
            std::string::npos);
  EXPECT_NE(explain_option_type_error("Input string x has no numeric value", opts).find("-gauge_x = 0.5,x"),
            std::string::npos);
}

TEST(ErrorReport, LeavesOtherMessagesAlone) {
  const auto opts = split_options_text("-d0 abc");
  EXPECT_EQ(explain_option_type_error("Option -d0 = -1 is out of range: allowed d0 > 0", opts), "");
  // No key holds the value (a string typed elsewhere): the original message stays.
  EXPECT_EQ(explain_option_type_error("Input string zzz has no numeric value", opts), "");
}

}  // namespace
