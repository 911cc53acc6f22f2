#include "sysid/order_search.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "tests/sysid/sysid_test_data.h"

namespace testbed::sysid {
namespace {

// The thesis's search (appendix A.1: na 2..5, nb 1..3, nc 0..2, nk 0..2, 108 structures) on
// data from its own resulting model must return that model's orders.
TEST(OrderSearch, FindsTheThesisOrdersAmongAll108Structures) {
  const PolynomialModel truth = test::thesis_force_model();
  const IoData estimation = test::thesis_experiment(truth, 4000, 1e-3, 51);
  const IoData validation = test::thesis_experiment(truth, 2000, 1e-3, 52);
  fmt::print("noise std 1e-3, N est 4000 / val 2000, output SNR {:.1f} dB\n",
             test::output_snr_db(truth, estimation));
  const std::vector<OrderSearchRow> rows = OrderSearch().run(estimation, validation);
  fmt::print("{}", OrderSearch::format_table(rows, 12));
  ASSERT_EQ(rows.size(), 108u);
  EXPECT_EQ(rows.front().orders, (ModelOrders{3, 2, 0, 2}));
  EXPECT_TRUE(rows.front().residuals_white);
  // Free-run fit against a record carrying integrated noise: high, but not near 100.
  EXPECT_GT(rows.front().validation_fit_percent, 95.0);
}

TEST(OrderSearch, FindsTheArmaxOrdersWhenTheNoiseIsColoured) {
  const PolynomialModel truth = test::thesis_force_model(0.5);
  const IoData estimation = test::thesis_experiment(truth, 4000, 1e-3, 53);
  const IoData validation = test::thesis_experiment(truth, 2000, 1e-3, 54);
  OrderSearchOptions options;
  options.na_min = options.na_max = 3;  // a narrower grid keeps the test fast
  const std::vector<OrderSearchRow> rows = OrderSearch(options).run(estimation, validation);
  fmt::print("{}", OrderSearch::format_table(rows, 8));
  EXPECT_EQ(rows.front().orders, (ModelOrders{3, 2, 1, 2}));
}

TEST(OrderSearch, RejectsAnEmptyRange) {
  OrderSearchOptions options;
  options.nb_min = 3;
  options.nb_max = 1;
  EXPECT_THROW(OrderSearch{options}, std::invalid_argument);
}

}  // namespace
}  // namespace testbed::sysid
