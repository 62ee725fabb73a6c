// The dynamical matrix of soft spheres: two overlapping spheres by hand, the Hessian against finite
// differences of the forces, compressed crystals against their analytic phonon spectra, and jammed
// packings just above onset with rattlers removed: d zero modes (translations), d N' - d non-zero,
// and a density of states with weight down to low frequency.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "soft/compression_series.hpp"
#include "soft/dynamical_matrix.hpp"
#include "soft/series_document.hpp"
#include "soft/soft_system.hpp"
#include "support/lattices.hpp"

using namespace hardpack;
using namespace hardpack::soft;

namespace {

constexpr double pi = 3.14159265358979323846;

// Bravais lattice with nearest-neighbour vectors `bonds` (both signs listed), each overlapping with
// radial stiffness k and tangential stiffness t = V'/r: D(q) = sum_b K_b (1 - cos q.b), K_b = k n n^T
// + t (I - n n^T). Its eigenvalues at every wavevector q in `wavevectors`, sorted.
std::vector<double> lattice_phonons(const std::vector<std::vector<double>>& bonds, double k, double t,
                                    const std::vector<std::vector<double>>& wavevectors) {
  const int d = static_cast<int>(bonds[0].size());
  std::vector<double> values;
  for (const std::vector<double>& q : wavevectors) {
    Eigen::MatrixXd dq = Eigen::MatrixXd::Zero(d, d);
    for (const std::vector<double>& b : bonds) {
      double qb = 0, length2 = 0;
      for (int a = 0; a < d; ++a) qb += q[a] * b[a], length2 += b[a] * b[a];
      for (int a = 0; a < d; ++a)
        for (int c = 0; c < d; ++c)
          dq(a, c) += ((a == c ? t : 0) + (k - t) * b[a] * b[c] / length2) * (1 - std::cos(qb));
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(dq);
    for (int a = 0; a < d; ++a) values.push_back(solver.eigenvalues()[a]);
  }
  std::sort(values.begin(), values.end());
  return values;
}

// The largest |a_k - b_k| of two sorted spectra of the same length.
double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  return worst;
}

Packing random_start(int dimension, std::size_t count, std::uint64_t seed) {
  Packing packing = testing::random_packing(dimension, count, 10.0, 0.5, 0.5, seed);
  if (dimension == 2)
    for (std::size_t i = count / 2; i < count; ++i) packing.radii[i] = 0.7;  // bidisperse 1:1.4
  set_packing_fraction(packing, dimension == 2 ? 0.86 : 0.66);
  return packing;
}

}  // namespace

TEST_CASE("two overlapping spheres: the pair block by hand, d translational zero modes") {
  for (int d : {2, 3})
    for (double alpha : {2.0, 2.5}) {
      CAPTURE(d);
      CAPTURE(alpha);
      // sigma = 1, separation 0.8 along (3, 4, 0)/5 (and the other particle at the centre): u = 0.2.
      Packing packing;
      packing.dimension = d;
      packing.box.assign(d, 10.0);
      packing.radii = {0.5, 0.5};
      packing.positions.assign(2 * d, 5.0);
      const double n[3] = {0.6, 0.8, 0};
      for (int a = 0; a < d; ++a) packing.positions[d + a] += 0.8 * n[a];
      const double epsilon = 3;
      const Eigen::MatrixXd m = dynamical_matrix(packing, {epsilon, alpha});
      REQUIRE(m.rows() == 2 * d);
      const double k = (alpha - 1) * epsilon * std::pow(0.2, alpha - 2);  // V''
      const double t = -epsilon * std::pow(0.2, alpha - 1) / 0.8;         // V' / r
      for (int a = 0; a < d; ++a)
        for (int b = 0; b < d; ++b) {
          const double expected = (a == b ? t : 0) + (k - t) * n[a] * n[b];
          CHECK(m(a, b) == doctest::Approx(expected).epsilon(1e-13));
          CHECK(m(d + a, d + b) == doctest::Approx(expected).epsilon(1e-13));
          CHECK(m(a, d + b) == doctest::Approx(-expected).epsilon(1e-13));
          CHECK(m(d + a, b) == doctest::Approx(-expected).epsilon(1e-13));
        }
      // Eigenvalues: 2k (stretch), 2t (d - 1, the pair's rotation: negative, repulsion), 0 (d, translations).
      const VibrationalSpectrum spectrum = compute_vibrational_spectrum(packing, {epsilon, alpha}, {false, 1e-10, 4});
      CHECK(spectrum.zero_modes == static_cast<std::size_t>(d));
      CHECK(spectrum.negative_modes == static_cast<std::size_t>(d - 1));
      REQUIRE(spectrum.frequencies.size() == 1);
      CHECK(spectrum.frequencies[0] == doctest::Approx(std::sqrt(2 * k)).epsilon(1e-13));
      CHECK(spectrum.eigenvalues.front() == doctest::Approx(2 * t).epsilon(1e-13));
      // A uniform translation is annihilated exactly.
      for (int a = 0; a < d; ++a) {
        Eigen::VectorXd translation = Eigen::VectorXd::Zero(2 * d);
        translation[a] = translation[d + a] = 1;
        CHECK((m * translation).norm() < 1e-14 * m.norm());
      }
      // Both spheres' contact is a rattler pair (one contact each): removed, nothing is left.
      CHECK(compute_vibrational_spectrum(packing, {epsilon, alpha}).particles == 0);
    }
}

// Rattlers sit on their contacts at vanishing overlap (zero force), so every difference across them
// straddles a kink: the differences are taken on the packing with its rattlers deleted, and compared
// with the matrix of the whole packing with the rattlers removed (the same rows, in the same order).
TEST_CASE("the Hessian is minus the forces' central differences (random packings above jamming)") {
  for (int d : {2, 3})
    for (double alpha : {2.0, 2.5}) {
      CAPTURE(d);
      CAPTURE(alpha);
      const SoftPotential potential{1.0, alpha};
      JammingOnset onset = find_jamming_onset(random_start(d, 100, 11), potential);
      Packing packing = onset.packing;
      set_packing_fraction(packing, onset.jammed_packing_fraction + 1e-2);
      REQUIRE(minimise_soft(packing, potential).converged());
      ContactNetworkOptions overlapping;
      overlapping.gap_tolerance = 0;
      const std::vector<std::uint8_t> rattler = compute_contact_network(packing, overlapping).rattler;
      const Eigen::MatrixXd m = dynamical_matrix(packing, potential, rattler);
      Packing backbone = packing;
      backbone.positions.clear();
      backbone.radii.clear();
      for (std::size_t i = 0; i < packing.size(); ++i)
        if (!rattler[i]) {
          backbone.radii.push_back(packing.radii[i]);
          for (int a = 0; a < d; ++a) backbone.positions.push_back(packing.positions[i * d + a]);
        }
      REQUIRE(m.rows() == static_cast<Eigen::Index>(backbone.positions.size()));
      // h well inside the closest pair's distance to contact (|relative gap| sigma), so that no
      // difference straddles a contact or, Hertzian, spans much of a small overlap (V'' ~ u^(1/2)).
      ContactNetworkOptions near;
      near.gap_tolerance = 1e-3;
      double closest = 1e-3;
      for (const Contact& c : compute_contact_network(backbone, near).contacts) closest = std::min(closest, std::abs(c.gap));
      REQUIRE(closest > 1e-5);
      const double h = 1e-2 * closest * backbone.mean_diameter();
      SoftSystem system(backbone, potential, 0.1);
      std::vector<double> up, down;
      double worst = 0;
      for (std::size_t k = 0; k < backbone.positions.size(); ++k) {
        std::vector<double> x = backbone.positions;
        x[k] += h;
        system.evaluate(x, up);
        x[k] -= 2 * h;
        system.evaluate(x, down);
        for (std::size_t l = 0; l < x.size(); ++l)
          worst = std::max(worst, std::abs(-(up[l] - down[l]) / (2 * h) - m(l, k)));
      }
      const double largest = m.cwiseAbs().maxCoeff();
      MESSAGE(d << "D alpha " << alpha << ": " << backbone.size() << " of " << packing.size() << " particles, closest gap "
                << closest << ", h " << h << ", largest |M - finite difference| " << worst / largest << " of max |M| " << largest);
      CHECK(worst < 1e-6 * largest);
    }
}

TEST_CASE("compressed crystals: the spectrum is the lattice's phonons at the box's wavevectors") {
  for (double alpha : {2.0, 2.5}) {
    CAPTURE(alpha);
    const double u = 0.05;
    SUBCASE("triangular 6 x 4 cells (48 disks)") {
      const int nx = 6, ny = 4;
      const Packing packing = testing::triangular(nx, ny, 0.5 / (1 - u));  // nearest neighbours at 1
      const double sigma = 1 / (1 - u);
      std::vector<std::vector<double>> bonds, wavevectors;
      for (int k = 0; k < 6; ++k) bonds.push_back({std::cos(k * pi / 3), std::sin(k * pi / 3)});
      for (int m = 0; m < nx; ++m)
        for (int n = 0; n < 2 * ny; ++n) wavevectors.push_back({2 * pi * m / nx, 2 * pi * n / (ny * std::sqrt(3.0))});
      const double k = (alpha - 1) / (sigma * sigma) * std::pow(u, alpha - 2), t = -std::pow(u, alpha - 1) / sigma;
      const std::vector<double> expected = lattice_phonons(bonds, k, t, wavevectors);
      const VibrationalSpectrum spectrum = compute_vibrational_spectrum(packing, {1.0, alpha});
      CHECK(spectrum.rattlers == 0);
      CHECK(spectrum.zero_modes == 2);
      CHECK(spectrum.negative_modes == 0);
      const double error = largest_difference(spectrum.eigenvalues, expected) / expected.back();
      MESSAGE("triangular alpha " << alpha << ": largest eigenvalue difference " << error << " of " << expected.back());
      CHECK(error < 1e-13);
    }
    SUBCASE("FCC 3 x 3 x 3 cubic cells (108 spheres)") {
      const int n = 3;
      const double nearest = std::sqrt(0.5), sigma = nearest / (1 - u);
      const Packing packing = testing::face_centred_cubic(n, sigma / 2);
      std::vector<std::vector<double>> bonds, wavevectors;
      for (int a = 0; a < 3; ++a)
        for (int sa : {-1, 1})
          for (int sb : {-1, 1}) {
            std::vector<double> b(3, 0.0);
            b[a] = 0.5 * sa;
            b[(a + 1) % 3] = 0.5 * sb;
            bonds.push_back(b);
          }
      // One representative of each wavevector class: q ~ q + 2 pi (1, 1, 1) (the reciprocal BCC lattice).
      for (int m1 = 0; m1 < n; ++m1)
        for (int m2 = 0; m2 < 2 * n; ++m2)
          for (int m3 = 0; m3 < 2 * n; ++m3) wavevectors.push_back({2 * pi * m1 / n, 2 * pi * m2 / n, 2 * pi * m3 / n});
      const double k = (alpha - 1) / (sigma * sigma) * std::pow(u, alpha - 2), t = -std::pow(u, alpha - 1) / sigma / nearest;
      const std::vector<double> expected = lattice_phonons(bonds, k, t, wavevectors);
      const VibrationalSpectrum spectrum = compute_vibrational_spectrum(packing, {1.0, alpha});
      CHECK(spectrum.zero_modes == 3);
      CHECK(spectrum.negative_modes == 0);
      const double error = largest_difference(spectrum.eigenvalues, expected) / expected.back();
      MESSAGE("FCC alpha " << alpha << ": largest eigenvalue difference " << error << " of " << expected.back());
      CHECK(error < 1e-13);
    }
  }
}

// The fraction of the positive modes below a tenth of the largest frequency: (1/10)^d for a Debye
// solid (D ~ omega^(d - 1)), ~0.1 on the plateau of a packing at onset (flat D down to omega* ->
// 0); measured 0.091-0.095 here, 0.013-0.03 at dphi = 0.1.
double low_frequency_fraction(const VibrationalSpectrum& spectrum) {
  std::size_t low = 0;
  for (const double omega : spectrum.frequencies) low += omega < 0.1 * spectrum.frequencies.back();
  return static_cast<double>(low) / static_cast<double>(spectrum.frequencies.size());
}

TEST_CASE("jammed just above onset, rattlers removed: d zero modes, d N' - d non-zero, a low-frequency plateau") {
  for (int d : {2, 3})
    for (std::uint64_t seed : {1, 2}) {
      CAPTURE(d);
      CAPTURE(seed);
      const SoftPotential harmonic{1.0, 2.0};
      const std::size_t count = d == 2 ? 128 : 256;  // 2D N = 256 onsets take 5-7 s
      const JammingOnset onset = find_jamming_onset(random_start(d, count, seed), harmonic);
      const VibrationalSpectrum spectrum = compute_vibrational_spectrum(onset.packing, harmonic);
      REQUIRE(spectrum.particles == onset.network.backbone_particles);
      CHECK(spectrum.zero_modes == static_cast<std::size_t>(d));
      CHECK(spectrum.negative_modes == 0);
      CHECK(spectrum.frequencies.size() == d * spectrum.particles - d);
      // The zero modes at round-off, the softest real mode far above the tolerance (1e-10 lambda_max):
      // no floppy mode hides near it.
      const double top = spectrum.eigenvalues.back();
      const double softest = spectrum.frequencies.front() * spectrum.frequencies.front() / top;
      double largest_zero = 0;
      for (std::size_t k = 0; k < spectrum.zero_modes; ++k) largest_zero = std::max(largest_zero, std::abs(spectrum.eigenvalues[k]) / top);
      CHECK(largest_zero < 1e-14);
      CHECK(softest > 1e3 * spectrum.zero_mode_tolerance);
      // The plateau: the lowest four of 40 bins (below omega_max / 10) all occupied, holding at least
      // five times Debye's (1/10)^2 share, and more than twice the share of the same packing at dphi = 0.1.
      Packing deep = onset.packing;
      set_packing_fraction(deep, onset.jammed_packing_fraction + 0.1);
      REQUIRE(minimise_soft(deep, harmonic).converged());
      const VibrationalSpectrum deeper = compute_vibrational_spectrum(deep, harmonic);
      const double low = low_frequency_fraction(spectrum), deep_low = low_frequency_fraction(deeper);
      MESSAGE(d << "D N = " << count << " seed " << seed << ": N' " << spectrum.particles << ", " << spectrum.zero_modes << " zero modes (largest "
              << largest_zero << " lambda_max), " << spectrum.frequencies.size() << " positive (softest " << softest
              << " lambda_max); share below omega_max / 10: " << low << " at onset, " << deep_low << " at dphi = 0.1; "
              << spectrum.seconds << " s; onset " << onset.seconds << " s");
      for (int bin = 0; bin < 4; ++bin) CHECK(spectrum.density[bin] > 0);
      CHECK(low > 0.05);
      CHECK(low > 2 * deep_low);
    }
}

TEST_CASE("compression series: spectra at the chosen steps, in the series document") {
  const SoftPotential harmonic{1.0, 2.0};
  const JammingOnset onset = find_jamming_onset(random_start(3, 128, 3), harmonic);
  SeriesSpectra spectra;
  spectra.steps = {0, 2};
  const std::vector<double> grid = {1e-4, 1e-3, 1e-2};
  const std::vector<CompressionStep> series = compress_above_jamming(onset, harmonic, grid, {}, {}, spectra);
  REQUIRE(series.size() == 3);
  CHECK_FALSE(series[1].spectrum);
  for (const std::size_t k : spectra.steps) {
    REQUIRE(series[k].spectrum);
    const VibrationalSpectrum& spectrum = *series[k].spectrum;
    // Above jamming, rattlers removed: the translations only, no floppy or unstable mode.
    CHECK(spectrum.zero_modes == 3);
    CHECK(spectrum.negative_modes == 0);
    CHECK(spectrum.frequencies.size() == 3 * spectrum.particles - 3);
    // The step's own rattler count: the iterative rule's, as in the series' column.
    CHECK(static_cast<double>(spectrum.rattlers) == doctest::Approx(series[k].iterative_rattler_fraction * 128).epsilon(1e-12));
  }
  // Compression stiffens the softest modes (omega* ~ dphi^(1/2)).
  CHECK(series[2].spectrum->frequencies.front() > series[0].spectrum->frequencies.front());
  const nlohmann::json document = series_to_json(series);
  CHECK_FALSE(document["steps"][1].contains("spectrum"));
  CHECK(document["steps"][2]["spectrum"]["zero_modes"] == 3);
  CHECK(document["steps"][2]["spectrum"]["eigenvalues"].size() == series[2].spectrum->eigenvalues.size());
  CHECK(document["steps"][2]["spectrum"]["density_of_states"]["density"].size() == 40);

  // Refused before the first minimisation: a step beyond the schedule, bad options, too many particles.
  spectra.steps = {3};
  CHECK_THROWS_WITH_AS(compress_above_jamming(onset, harmonic, grid, {}, {}, spectra), doctest::Contains("step 3"),
                       std::invalid_argument);
  spectra.steps = {0};
  spectra.options.histogram_bins = 0;
  CHECK_THROWS_WITH_AS(compress_above_jamming(onset, harmonic, grid, {}, {}, spectra), doctest::Contains("histogram_bins"),
                       std::invalid_argument);
  spectra.options = {};
  const Packing large = testing::random_packing(3, max_dynamical_matrix_particles + 1, 20.0, 0.5, 0.5, 1);
  CHECK_THROWS_WITH_AS(minimise_along(large, harmonic, {0.7}, std::nan(""), {}, {}, spectra), doctest::Contains("limited to 2000"),
                       std::invalid_argument);
}

TEST_CASE("bad input: too many particles refused up front with the memory, bad options named") {
  const Packing large = testing::random_packing(3, max_dynamical_matrix_particles + 1, 20.0, 0.5, 0.5, 1);
  CHECK_THROWS_WITH_AS(dynamical_matrix(large, {1.0, 2.0}), doctest::Contains("limited to 2000 particles, got 2001"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(compute_vibrational_spectrum(large, {1.0, 2.0}), doctest::Contains("GB"), std::invalid_argument);
  const Packing crystal = testing::square(3, 0.55);
  CHECK_THROWS_WITH_AS(compute_vibrational_spectrum(crystal, {1.0, 2.0}, {true, -1, 40}), doctest::Contains("zero_mode_tolerance"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(compute_vibrational_spectrum(crystal, {1.0, 2.0}, {true, 1e-10, 0}), doctest::Contains("histogram_bins"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(dynamical_matrix(crystal, {1.0, 2.0}, {1, 0}), doctest::Contains("2 removal flags for 9"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(dynamical_matrix(crystal, {1.0, 0.5}), doctest::Contains("alpha"), std::invalid_argument);
}
