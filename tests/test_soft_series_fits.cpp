// The fits of soft series (soft/series_fits.hpp): exact data from Göncü et al.'s Eq. 3 and Eq. 4 and
// exact power laws give back their parameters; with Gaussian noise over many draws the standard
// errors cover the truth as often as they should (about 68 % within one error, nearly all within
// three). Then the physics, on 3D N = 256 series above the onset averaged over seeds: p ~ dphi^b with
// b = alpha - 1 (O'Hern et al. 2003) and C* - 2d ~ dphi^a with a = 1/2.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "soft/compression_series.hpp"
#include "soft/series_fits.hpp"
#include "support/lattices.hpp"

using namespace hardpack;
using namespace hardpack::soft;

namespace {

// The paper's Table 1(b), w = 1: C_0 = 6, C_1 = 8.7363, alpha = 0.5662, nu_c = 0.6548; Eq. 3's typical
// phi_c = 0.13, phi_nu = 15.
constexpr double c0 = 6, c1 = 8.7363, alpha = 0.5662, nu_c = 0.6548, phi_c = 0.13, phi_nu = 15;

std::vector<double> nu_grid() {
  std::vector<double> nu;
  for (int k = 0; k < 40; ++k) nu.push_back(0.656 + k * 0.005);  // the paper's fit interval, to 0.851
  return nu;
}

double eq4(double nu) { return c0 + c1 * std::pow(nu / nu_c - 1, alpha); }
double eq3(double nu) { return phi_c * std::exp(-phi_nu * (nu / nu_c - 1)); }

// Counts how often |estimate - truth| <= k standard errors.
struct Coverage {
  int one = 0, three = 0, draws = 0;
  void add(const FittedValue& v, double truth) {
    one += std::abs(v.value - truth) <= v.standard_error;
    three += std::abs(v.value - truth) <= 3 * v.standard_error;
  }
  void check(const char* name, int trials) const {
    const double f1 = double(one) / trials, f3 = double(three) / trials;
    MESSAGE(std::string(name) << ": within 1 error " << f1 << ", within 3 errors " << f3 << " of " << trials << " draws");
    // 200 draws: the binomial spread of a 68 % fraction is 3.3 %, so [0.56, 0.80] is 3.6 sigma wide.
    CHECK(f1 > 0.56);
    CHECK(f1 < 0.80);
    CHECK(f3 > 0.96);
  }
};

}  // namespace

TEST_CASE("Eq. 4 and Eq. 3 from exact data give their parameters back") {
  const std::vector<double> nu = nu_grid();
  std::vector<double> c, r;
  for (const double v : nu) c.push_back(eq4(v)), r.push_back(eq3(v));
  const CoordinationFit free = fit_coordination(nu, c, 0.64);
  CHECK(free.critical_coordination.value == doctest::Approx(c0).epsilon(1e-7));
  CHECK(free.prefactor.value == doctest::Approx(c1).epsilon(1e-7));
  CHECK(free.exponent.value == doctest::Approx(alpha).epsilon(1e-7));
  CHECK(free.critical_packing_fraction.value == doctest::Approx(nu_c).epsilon(1e-9));
  CHECK(free.rms_residual < 1e-9);
  const CoordinationFit fixed = fit_coordination(nu, c, 0.64, 6.0);
  CHECK(fixed.critical_coordination_fixed);
  CHECK(fixed.exponent.value == doctest::Approx(alpha).epsilon(1e-7));
  CHECK(fixed.critical_packing_fraction.value == doctest::Approx(nu_c).epsilon(1e-9));
  const RattlerFractionFit rattlers = fit_rattler_fraction(nu, r, nu_c);
  CHECK(rattlers.critical_fraction.value == doctest::Approx(phi_c).epsilon(1e-9));
  CHECK(rattlers.decay_rate.value == doctest::Approx(phi_nu).epsilon(1e-9));

  // A power law, exact: y = 2.5 x^1.5 over five decades.
  std::vector<double> x, y;
  for (int k = 0; k <= 10; ++k) x.push_back(1e-6 * std::pow(10.0, k / 2.0)), y.push_back(2.5 * std::pow(x.back(), 1.5));
  const PowerLawFit law = fit_power_law(x, y);
  CHECK(law.exponent.value == doctest::Approx(1.5).epsilon(1e-12));
  CHECK(law.prefactor.value == doctest::Approx(2.5).epsilon(1e-10));
  CHECK(law.exponent.standard_error < 1e-12);
  CHECK(power_law_exponent(x, y) == law.exponent.value);
}

TEST_CASE("with noise the standard errors cover the truth") {
  const std::vector<double> nu = nu_grid();
  std::mt19937_64 engine(20261217);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Coverage free_c0, free_c1, free_alpha, free_nu_c, fixed_alpha, fixed_nu_c, rattler_c, rattler_nu, law_b, law_a;
  constexpr int trials = 200;
  std::vector<double> x;
  for (int k = 0; k <= 12; ++k) x.push_back(1e-6 * std::pow(10.0, k / 2.0));
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> c, r, y;
    // Noise within the paper's Fig. 7(d) (C* within 1 %: 0.02 is 0.2-0.3 %; at 0.05 nu_c passes the
    // first point in 1 draw of 6, where the errors are no longer Gaussian) and phi_r within 0.005.
    for (const double v : nu) c.push_back(eq4(v) + 0.02 * gauss(engine)), r.push_back(eq3(v) + 0.005 * gauss(engine));
    for (const double v : x) y.push_back(2.5 * std::pow(v, 1.5) * std::exp(0.1 * gauss(engine)));
    const CoordinationFit free = fit_coordination(nu, c, 0.64);
    free_c0.add(free.critical_coordination, c0);
    free_c1.add(free.prefactor, c1);
    free_alpha.add(free.exponent, alpha);
    free_nu_c.add(free.critical_packing_fraction, nu_c);
    const CoordinationFit fixed = fit_coordination(nu, c, 0.64, 6.0);
    fixed_alpha.add(fixed.exponent, alpha);
    fixed_nu_c.add(fixed.critical_packing_fraction, nu_c);
    const RattlerFractionFit rattlers = fit_rattler_fraction(nu, r, nu_c);
    rattler_c.add(rattlers.critical_fraction, phi_c);
    rattler_nu.add(rattlers.decay_rate, phi_nu);
    const PowerLawFit law = fit_power_law(x, y);
    law_b.add(law.exponent, 1.5);
    law_a.add(law.prefactor, 2.5);
  }
  free_c0.check("Eq. 4 C_0", trials);
  free_c1.check("Eq. 4 C_1", trials);
  free_alpha.check("Eq. 4 alpha", trials);
  free_nu_c.check("Eq. 4 nu_c", trials);
  fixed_alpha.check("Eq. 4 (C_0 = 6) alpha", trials);
  fixed_nu_c.check("Eq. 4 (C_0 = 6) nu_c", trials);
  rattler_c.check("Eq. 3 phi_c", trials);
  rattler_nu.check("Eq. 3 phi_nu", trials);
  law_b.check("power law b", trials);
  law_a.check("power law A", trials);
}

TEST_CASE("too few points and bad values are errors") {
  CHECK_THROWS_AS(fit_coordination({0.66, 0.67, 0.68, 0.69}, {6, 7, 8, 9}, 0.65), std::invalid_argument);
  CHECK_THROWS_AS(fit_rattler_fraction({0.66, 0.67}, {0.1, 0.05}, 0.65), std::invalid_argument);
  CHECK_THROWS_AS(fit_rattler_fraction({0.64, 0.67, 0.7}, {0.1, 0.05, 0.01}, 0.65), std::invalid_argument);
  CHECK_THROWS_AS(fit_power_law({1, 2}, {1, -1}), std::invalid_argument);
}

TEST_CASE("3D N = 256 above jamming, seeds 1-4: p ~ dphi^(alpha - 1), C* - 6 ~ dphi^(1/2)") {
  const std::vector<double> grid = logarithmic_grid(1e-5, 1e-1, 2);
  for (const double exponent : {2.0, 2.5}) {
    CAPTURE(exponent);
    std::vector<double> mean_pressure(grid.size()), mean_excess(grid.size());
    constexpr int seeds = 4;
    for (int seed = 1; seed <= seeds; ++seed) {
      Packing start = testing::random_packing(3, 256, 10.0, 0.5, 0.5, seed);
      set_packing_fraction(start, 0.66);
      const JammingOnset onset = find_jamming_onset(start, {1.0, exponent});
      const std::vector<CompressionStep> series = compress_above_jamming(onset, {1.0, exponent}, grid);
      for (std::size_t k = 0; k < grid.size(); ++k) {
        mean_pressure[k] += series[k].pressure / seeds;
        mean_excess[k] += (series[k].backbone_coordination - 6) / seeds;
      }
    }
    std::string excess_text;
    for (const double e : mean_excess) excess_text += std::to_string(e) + " ";
    MESSAGE("C* - 6 along dphi 1e-5 ... 1e-1: " << excess_text);
    const PowerLawFit pressure = fit_power_law(std::vector<double>(grid.begin(), grid.begin() + 7),
                                               std::vector<double>(mean_pressure.begin(), mean_pressure.begin() + 7));
    MESSAGE("p exponent over 1e-5 ... 1e-2: " << pressure.exponent.value << " +- " << pressure.exponent.standard_error);
    CHECK(std::abs(pressure.exponent.value - (exponent - 1)) < 0.1);
    std::vector<double> upper(grid.begin() + 2, grid.end()), excess(mean_excess.begin() + 2, mean_excess.end());
    const PowerLawFit coordination = fit_power_law(upper, excess);
    MESSAGE("C* - 6 exponent over 1e-4 ... 1e-1: " << coordination.exponent.value << " +- "
            << coordination.exponent.standard_error);
    CHECK(std::abs(coordination.exponent.value - 0.5) < 0.15);
  }
}
