#include "experiment/confidence.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

using namespace hublab;

// References: mpmath at 40 digits (betainc, findroot on the CDF), except
// where a closed form is named.
TEST_CASE("incomplete beta - a polynomial case by hand and the symmetry") {
  // I_x(2, 5) = sum_{j=2}^{6} C(6, j) x^j (1 - x)^(6 - j) at x = 0.3: 0.579825 exactly.
  CHECK(incomplete_beta(0.3, 2, 5) == Approx(0.579825).epsilon(1e-13));
  CHECK(incomplete_beta(0.7, 5, 2) == Approx(1 - 0.579825).epsilon(1e-13));
  // I_x(1, 1) = x; the ends.
  CHECK(incomplete_beta(0.37, 1, 1) == Approx(0.37).epsilon(1e-14));
  CHECK(incomplete_beta(0.0, 2, 3) == 0.0);
  CHECK(incomplete_beta(1.0, 2, 3) == 1.0);
  CHECK_THROWS_AS(incomplete_beta(1.5, 2, 3), std::invalid_argument);
  CHECK_THROWS_AS(incomplete_beta(0.5, 0, 3), std::invalid_argument);
}

TEST_CASE("student t cdf - mpmath references, both signs") {
  CHECK(student_t_cdf(1.5, 2.5) == Approx(0.87608177345685187).epsilon(1e-12));
  CHECK(student_t_cdf(-0.3, 7) == Approx(0.38644502520106714).epsilon(1e-12));
  CHECK(student_t_cdf(0.0, 4) == 0.5);
  // df = 1 is Cauchy: 1/2 + atan(t) / pi.
  CHECK(student_t_cdf(2.0, 1) == Approx(0.5 + std::atan(2.0) / M_PI).epsilon(1e-13));
}

TEST_CASE("student t quantile - exact, not a three-decimal table") {
  const struct { double df, q; } k975[] = {{3, 3.1824463052837096}, {4, 2.7764451051977944}, {5, 2.5705818356363155},
                                          {10, 2.2281388519862747}, {30, 2.0422724563012383}, {100, 1.9839715185235523},
                                          {1000, 1.9623390808264085}};
  for (const auto& k : k975) {
    INFO("df " << k.df);
    CHECK(student_t_quantile(0.975, k.df) == Approx(k.q).epsilon(1e-12));
    CHECK(student_t_quantile(0.025, k.df) == Approx(-k.q).epsilon(1e-12));
  }
  CHECK(student_t_quantile(0.995, 7) == Approx(3.4994832973504939).epsilon(1e-12));
  CHECK(student_t_quantile(0.9, 3.5) == Approx(1.5765766051364051).epsilon(1e-12));
  CHECK(student_t_quantile(0.999999, 3) == Approx(103.29946778041934).epsilon(1e-11));
  // Closed forms: df = 1, tan(pi (p - 1/2)); df = 2, (2p - 1) / sqrt(2 p (1 - p)).
  CHECK(student_t_quantile(0.975, 1) == Approx(12.706204736174707).epsilon(1e-13));
  CHECK(student_t_quantile(0.975, 2) == Approx(4.302652729749464).epsilon(1e-13));
  CHECK(student_t_quantile(0.5, 9) == 0.0);
  // The quantile inverts the CDF.
  for (double df : {1.5, 3.0, 6.0, 25.0})
    for (double p : {0.6, 0.9, 0.99}) CHECK(student_t_cdf(student_t_quantile(p, df), df) == Approx(p).epsilon(1e-13));
  // Far tails, the centre and small df, where 1 - p, df / (df + t^2) or t^2 would round or overflow.
  CHECK(student_t_quantile(1e-300, 5) == Approx(-1.5683925590993378e+60).epsilon(1e-11));
  CHECK(student_t_quantile(0.5 + 1e-10, 4) == Approx(2.6666666666666667e-10).epsilon(1e-5));  // p itself is rounded at 1e-7 of the gap
  CHECK(student_t_quantile(0.975, 0.1) == Approx(1682362288745.0282).epsilon(1e-10));
  CHECK(student_t_quantile(0.975, 0.5) == Approx(164.55767348048853).epsilon(1e-12));
  CHECK(student_t_quantile(0.6, 1e5) == Approx(0.25334777715717994).epsilon(1e-10));
  CHECK_THROWS_AS(student_t_cdf(1.0, std::numeric_limits<double>::infinity()), std::invalid_argument);
  CHECK_THROWS_AS(student_t_quantile(1.0, 3), std::invalid_argument);
  CHECK_THROWS_AS(student_t_quantile(0.5, 0), std::invalid_argument);
}

TEST_CASE("mean intervals - by hand") {
  // 1, 2, 3, 4, 5: mean 3, sd sqrt(2.5), se sqrt(0.5); t_{0.975, 4} = 2.7764451051977944.
  const std::vector<double> x = {1, 2, 3, 4, 5};
  const MeanInterval m = column_intervals(x, 5, 1, 0.95)[0];
  const double half = 2.7764451051977944 * std::sqrt(0.5);
  CHECK(m.mean == Approx(3.0));
  CHECK(m.lo == Approx(3.0 - half).epsilon(1e-13));
  CHECK(m.hi == Approx(3.0 + half).epsilon(1e-13));
  const MeanInterval one = column_intervals({7.5}, 1, 1, 0.95)[0];
  CHECK((one.mean == 7.5 && one.lo == 7.5 && one.hi == 7.5));
  CHECK_THROWS_AS(column_intervals(x, 5, 1, 1.0), std::invalid_argument);

  // Columns of a row-major table: column 0 is x, column 1 a constant.
  std::vector<double> table;
  for (double v : x) { table.push_back(v); table.push_back(2.0); }
  const auto cols = column_intervals(table, 5, 2, 0.95);
  REQUIRE(cols.size() == 2);
  CHECK(cols[0].lo == Approx(m.lo).epsilon(1e-15));
  CHECK(cols[0].hi == Approx(m.hi).epsilon(1e-15));
  CHECK((cols[1].lo == 2.0 && cols[1].hi == 2.0));
  CHECK_THROWS_AS(column_intervals(table, 4, 2, 0.95), std::invalid_argument);
  CHECK_THROWS_AS(column_intervals({}, 0, 0, 0.95), std::invalid_argument);
}
