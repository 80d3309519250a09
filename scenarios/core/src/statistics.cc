#include "scenarios/core/statistics.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace scenarios {
namespace {

constexpr double kPi = 3.14159265358979323846;

void CheckConfidence(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument("confidence must be in (0, 1), got " + std::to_string(confidence));
  }
}

// ln C(n, k).
double LogChoose(int n, int k) { return std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0); }

// Linear interpolation between order statistics (R's type 7) of sorted values.
double SortedQuantile(const std::vector<double>& sorted, double q) {
  const double pos = q * (sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - lo) * (sorted[hi] - sorted[lo]);
}

// The continued fraction of I_x(a, b) (Numerical Recipes 6.4, modified Lentz); converges fast for x < (a+1)/(a+b+2).
double BetaContinuedFraction(double a, double b, double x) {
  constexpr int kMaxIterations = 500;
  constexpr double kEps = 1e-15, kTiny = 1e-300;
  const double qab = a + b, qap = a + 1.0, qam = a - 1.0;
  double c = 1.0, d = 1.0 - qab * x / qap;
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxIterations; ++m) {
    const int m2 = 2 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < kEps) break;
  }
  return h;
}

}  // namespace

double NormalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("NormalQuantile: p must be in (0, 1), got " + std::to_string(p));
  // Acklam's coefficients (central region |p - 0.5| <= 0.47575, tails beyond).
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01,  -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double x;
  if (p < kLow || p > 1.0 - kLow) {
    const double q = std::sqrt(-2.0 * std::log(p < kLow ? p : 1.0 - p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    if (p > 1.0 - kLow) x = -x;
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  // One Halley step on the exact CDF takes the approximation's 1.15e-9 to machine precision.
  const double e = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = e * std::sqrt(2.0 * kPi) * std::exp(x * x / 2.0);
  return x - u / (1.0 + x * u / 2.0);
}

double TwoSidedZ(double confidence) {
  CheckConfidence(confidence);
  return NormalQuantile(1.0 - (1.0 - confidence) / 2.0);
}

ConfidenceInterval WilsonInterval(int successes, int n, double confidence) {
  if (n < 1 || successes < 0 || successes > n) {
    throw std::invalid_argument("WilsonInterval: need 0 <= successes <= n and n >= 1, got " +
                                std::to_string(successes) + " of " + std::to_string(n));
  }
  const double z = TwoSidedZ(confidence), z2 = z * z;
  const double p = static_cast<double>(successes) / n;
  const double denom = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denom;
  // At 0 or n successes the bound is exactly 0 or 1; rounding must not put it a hair beyond.
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == n ? 1.0 : std::min(1.0, centre + half)};
}

ConfidenceInterval BootstrapMeanInterval(const std::vector<double>& values, double confidence, int resamples, std::uint64_t seed) {
  if (values.empty()) throw std::invalid_argument("BootstrapMeanInterval: no values");
  if (resamples < 1) throw std::invalid_argument("BootstrapMeanInterval: resamples must be >= 1");
  CheckConfidence(confidence);
  const size_t n = values.size();
  std::mt19937_64 rng(seed);
  std::vector<double> means(static_cast<size_t>(resamples));
  for (double& m : means) {
    double sum = 0.0;
    // Modulo rather than uniform_int_distribution, whose algorithm differs between standard libraries: the same
    // seed must give the same interval everywhere (the bias is below 2^-50 for any realistic n).
    for (size_t i = 0; i < n; ++i) sum += values[static_cast<size_t>(rng() % n)];
    m = sum / n;
  }
  std::sort(means.begin(), means.end());
  const double alpha = 1.0 - confidence;
  return {SortedQuantile(means, alpha / 2.0), SortedQuantile(means, 1.0 - alpha / 2.0)};
}

double FisherExactTwoSided(int a, int b, int c, int d) {
  if (a < 0 || b < 0 || c < 0 || d < 0) throw std::invalid_argument("FisherExactTwoSided: negative cell");
  const int row1 = a + b, row2 = c + d, col1 = a + c, n = row1 + row2;
  if (row1 == 0 || row2 == 0 || col1 == 0 || col1 == n) return 1.0;
  const double log_total = LogChoose(n, col1);
  auto log_p = [&](int x) { return LogChoose(row1, x) + LogChoose(row2, col1 - x) - log_total; };
  const double observed = log_p(a);
  // Tables as likely as the observed one up to rounding count too (R uses the same relative tolerance).
  const double limit = observed + std::log1p(1e-7);
  double p = 0.0;
  for (int x = std::max(0, col1 - row2); x <= std::min(row1, col1); ++x) {
    const double lp = log_p(x);
    if (lp <= limit) p += std::exp(lp);
  }
  return std::min(1.0, p);
}

double RegularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0.0 && b > 0.0 && x >= 0.0 && x <= 1.0)) {
    throw std::invalid_argument("RegularizedIncompleteBeta: need a, b > 0 and x in [0, 1]");
  }
  if (x == 0.0 || x == 1.0) return x;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * BetaContinuedFraction(a, b, x) / a;
  return 1.0 - front * BetaContinuedFraction(b, a, 1.0 - x) / b;
}

double StudentTCdf(double t, double df) {
  if (!(df > 0.0)) throw std::invalid_argument("StudentTCdf: df must be > 0");
  if (std::isnan(t)) return t;
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  // P(|T| > |t|) = I_{df / (df + t^2)}(df / 2, 1 / 2).
  const double tail = 0.5 * RegularizedIncompleteBeta(df / 2.0, 0.5, df / (df + t * t));
  return t > 0 ? 1.0 - tail : tail;
}

WelchTest WelchTTest(int n_a, double mean_a, double sd_a, int n_b, double mean_b, double sd_b) {
  WelchTest w;
  if (n_a < 2 || n_b < 2) return w;
  const double va = sd_a * sd_a / n_a, vb = sd_b * sd_b / n_b, se2 = va + vb;
  if (!(se2 > 0.0)) {
    w.p_value = mean_a == mean_b ? 1.0 : 0.0;
    return w;
  }
  w.t = (mean_b - mean_a) / std::sqrt(se2);
  w.df = se2 * se2 / (va * va / (n_a - 1) + vb * vb / (n_b - 1));
  w.p_value = std::min(1.0, RegularizedIncompleteBeta(w.df / 2.0, 0.5, w.df / (w.df + w.t * w.t)));
  return w;
}

}  // namespace scenarios
