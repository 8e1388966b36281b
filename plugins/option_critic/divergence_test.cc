#include "plugins/option_critic/divergence.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "core/errors.h"

namespace optionher::oc {
namespace {

TEST(Divergence, AllFiniteSpotsNanAndInfinityAnywhere) {
  std::vector<float> v(1000, 1.5f);
  EXPECT_TRUE(AllFinite(v.data(), v.size()));
  v[733] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(AllFinite(v.data(), v.size()));
  v[733] = -std::numeric_limits<float>::infinity();
  EXPECT_FALSE(AllFinite(v.data(), v.size()));
  v[733] = std::numeric_limits<float>::max();  // large but finite
  EXPECT_TRUE(AllFinite(v.data(), v.size()));
}

TEST(Divergence, GradientNormIsInfiniteWhereAdamsSquaresWouldBe) {
  std::vector<float> g(37, 0.0f);
  g[3] = 3e3f;
  g[36] = 4e3f;
  EXPECT_NEAR(GradientNorm(g.data(), g.size()), 5e3, 1e-3);
  g[5] = 2e19f;  // finite, but its square overflows float32 as in Adam's v = β₂v + (1 − β₂)g²
  EXPECT_FALSE(std::isfinite(GradientNorm(g.data(), g.size())));
}

TEST(Divergence, ErrorsCarryIterationQuantityReadingsAndAdvice) {
  DivergenceContext context{7, {}, "set algorithm.x=false"};
  context.Note("log_std_max", "largest intra-option log-std", 41.5);
  context.Note("max_log_ratio", "largest log importance ratio", 1.0);
  context.Note("max_log_ratio", "largest log importance ratio", 42.5);  // a later reading replaces it
  try {
    CheckFinite(context, std::nan(""), "value loss of option 1");
    ADD_FAILURE() << "expected a DivergenceError";
  } catch (const DivergenceError& e) {
    EXPECT_EQ(e.iteration(), 7);
    EXPECT_EQ(e.quantity(), "value loss of option 1");
    ASSERT_EQ(e.readings().size(), 2u);
    EXPECT_EQ(e.readings()[1].key, "max_log_ratio");
    EXPECT_DOUBLE_EQ(e.readings()[1].value, 42.5);
    EXPECT_EQ(e.advice(), "set algorithm.x=false");
    EXPECT_STREQ(e.what(), "diverged at iteration 7: value loss of option 1 is not finite (largest intra-option "
                           "log-std 41.5, largest log importance ratio 42.5); set algorithm.x=false");
  }
  EXPECT_NO_THROW(CheckFinite(context, 1e300, "loss"));
}

TEST(Divergence, AMetricIsNeverASilentNull) {
  const DivergenceContext context{3, {}, ""};
  EXPECT_NO_THROW(CheckMetricsFinite(context, {{"a", 1.0}, {"b", {0.5, 0.5}}, {"c", 4}}));
  try {
    CheckMetricsFinite(context, {{"a", 1.0}, {"option_usage", {0.5, std::nan("")}}});
    ADD_FAILURE() << "expected a DivergenceError";
  } catch (const DivergenceError& e) {
    EXPECT_EQ(e.quantity(), "metric \"option_usage\"");
  }
  EXPECT_THROW(CheckMetricsFinite(context, {{"loss", std::numeric_limits<double>::infinity()}}), DivergenceError);
}

}  // namespace
}  // namespace optionher::oc
