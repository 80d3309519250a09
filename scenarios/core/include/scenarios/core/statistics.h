// The statistics behind a scenario's verdicts (issue 12, item 5): confidence intervals for pooled metrics and
// the tests that compare a run with a baseline while accounting for seed noise. Plain C++, closed forms and
// textbook algorithms (Wilson 1927; Efron's percentile bootstrap; Fisher's exact test; Welch 1947; Acklam's
// inverse normal; Numerical Recipes 6.4 for the incomplete beta), so that every number can be checked by hand.
#pragma once

#include <cstdint>
#include <vector>

namespace scenarios {

struct ConfidenceInterval {
  double low = 0.0;
  double high = 0.0;
};

// The standard normal quantile: x with P(Z <= x) = p, for p in (0, 1) (Acklam's rational approximation refined by
// one Halley step: ~1e-15 relative). Throws std::invalid_argument outside (0, 1).
double NormalQuantile(double p);
// The two-sided z of a confidence level: NormalQuantile(1 - (1 - confidence) / 2); 1.959964 for 0.95.
double TwoSidedZ(double confidence);

// The Wilson score interval of a binomial proportion, successes of n, at `confidence` in (0, 1). Stays in [0, 1]
// and is sensible at 0 and n successes, unlike the normal approximation. Throws std::invalid_argument for n < 1,
// successes outside 0..n, or a confidence outside (0, 1).
ConfidenceInterval WilsonInterval(int successes, int n, double confidence);

// The percentile bootstrap interval of the mean of `values` (at least one): `resamples` resamples with
// replacement drawn by std::mt19937_64(seed), so the same inputs and seed give the same interval on every
// platform. Throws std::invalid_argument for no values, resamples < 1 or a confidence outside (0, 1).
ConfidenceInterval BootstrapMeanInterval(const std::vector<double>& values, double confidence, int resamples = 2000,
                               std::uint64_t seed = 1);

// Fisher's exact test of the 2x2 table [[a, b], [c, d]] (rows: groups, columns: success / failure), two-sided:
// the probability, under the hypergeometric null with the margins fixed, of every table no more likely than the
// one observed (R's fisher.test). 1 when a row or column is empty. Throws std::invalid_argument for a negative cell.
double FisherExactTwoSided(int a, int b, int c, int d);

// The regularized incomplete beta function I_x(a, b) for a, b > 0 and x in [0, 1] (continued fraction, modified
// Lentz). Throws std::invalid_argument outside that domain.
double RegularizedIncompleteBeta(double a, double b, double x);
// The Student-t distribution's CDF P(T <= t) with df > 0 degrees of freedom.
double StudentTCdf(double t, double df);

struct WelchTest {
  double t = 0.0;        // (mean_b - mean_a) / standard error; 0 when not testable
  double df = 0.0;       // Welch-Satterthwaite degrees of freedom
  double p_value = 1.0;  // two-sided
};
// Welch's unequal-variance t-test of two samples given as (n, mean, sample sd). Not testable (p = 1) when either
// sample has fewer than two values; with both sds 0 the difference is certain: p = 0 if the means differ, else 1.
WelchTest WelchTTest(int n_a, double mean_a, double sd_a, int n_b, double mean_b, double sd_b);

}  // namespace scenarios
