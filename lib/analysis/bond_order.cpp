#include "analysis/bond_order.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <boost/math/special_functions/factorials.hpp>
#include <boost/math/special_functions/spherical_harmonic.hpp>
#include <Eigen/Core>

#include "analysis/pair_search.hpp"
#include "core/geometry.hpp"

namespace hardpack {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr int max_degree = 12;
constexpr double vanishing_q = 1e-10;
// Boost evaluates double functions in long double by default; double is accurate enough here and
// several times faster.
constexpr boost::math::policies::policy<boost::math::policies::promote_double<false>> double_precision;

using Complex = std::complex<double>;

void check_neighbours(const Packing& packing, const WeightedNeighbourList& list) {
  if (list.offsets.empty() || list.particle_count() != packing.size())
    throw std::invalid_argument("bond order: the neighbour list must have one entry per particle");
  if (list.offsets.back() != list.neighbours.size())
    throw std::invalid_argument("bond order: the last offset must equal the number of neighbours");
  if (!list.weights.empty() && list.weights.size() != list.neighbours.size())
    throw std::invalid_argument("bond order: weights must be empty or one per neighbour");
  if (!std::all_of(list.weights.begin(), list.weights.end(), [](double w) { return w >= 0 && std::isfinite(w); }))
    throw std::invalid_argument("bond order: weights must be finite and non-negative");
  for (std::uint32_t j : list.neighbours)
    if (j >= packing.size()) throw std::invalid_argument("bond order: neighbour index out of range");
}

// Calls visit(weight, separation) for each bond of particle i, with separation the minimum image of
// x_j - x_i. Returns the total weight.
template <int Dim, class Visit>
double for_each_bond(const Packing& packing, const WeightedNeighbourList& list, std::size_t i, Visit visit) {
  double total_weight = 0;
  for (std::size_t b = list.offsets[i]; b < list.offsets[i + 1]; ++b) {
    const std::size_t j = list.neighbours[b];
    Eigen::Matrix<double, Dim, 1> separation;
    for (int a = 0; a < Dim; ++a) separation[a] = packing.position(j)[a] - packing.position(i)[a];
    packing.boundary.minimum_image(packing.box, separation.data());
    if (!(separation.squaredNorm() > 0))
      throw std::invalid_argument("bond order: particles " + std::to_string(i) + " and " + std::to_string(j) +
                                  " coincide; their bond has no direction");
    const double weight = list.weights.empty() ? 1.0 : list.weights[b];
    total_weight += weight;
    visit(weight, separation);
  }
  return total_weight;
}

// The non-zero (l l l; m1 m2 m3), m3 = -m1 - m2, for the w_l sum.
struct ThreeJTerm {
  int m1, m2, m3;
  double coefficient;
};

std::vector<ThreeJTerm> three_j_terms(int l) {
  std::vector<ThreeJTerm> terms;
  for (int m1 = -l; m1 <= l; ++m1) {
    for (int m2 = std::max(-l, -l - m1); m2 <= std::min(l, l - m1); ++m2) {
      const double c = wigner_3j(l, l, l, m1, m2, -m1 - m2);
      if (c != 0) terms.push_back({m1, m2, -m1 - m2, c});
    }
  }
  return terms;
}

// q_l and normalised w_l from the normalised q_lm (index m + l). w_l is the direction of the q_lm
// vector: NaN where q_l vanishes to round-off (q_2 of cubic lattices, say).
std::pair<double, double> invariants(int l, const std::vector<Complex>& qlm, const std::vector<ThreeJTerm>& terms) {
  double power = 0;
  for (const Complex& q : qlm) power += std::norm(q);
  const double q_l = std::sqrt(4 * std::numbers::pi / (2 * l + 1) * power);
  if (!(q_l > vanishing_q)) return {q_l, nan};
  Complex w = 0;
  for (const ThreeJTerm& t : terms) w += t.coefficient * qlm[t.m1 + l] * qlm[t.m2 + l] * qlm[t.m3 + l];
  return {q_l, w.real() / std::pow(power, 1.5)};
}

// The value where the empirical cumulative distribution of the finite values first reaches 1/2.
double half_point(std::vector<double> values) {
  std::erase_if(values, [](double v) { return std::isnan(v); });
  if (values.empty()) return nan;
  const auto half = values.begin() + (values.size() + 1) / 2 - 1;
  std::nth_element(values.begin(), half, values.end());
  return *half;
}

void check_region(const std::vector<std::uint8_t>& region, std::size_t n) {
  if (!region.empty() && region.size() != n)
    throw std::invalid_argument("bond order: the region needs one entry per particle");
}

// The particles the results describe: the region's, or every particle without one.
std::size_t region_size(const std::vector<std::uint8_t>& region, std::size_t n) {
  return region.empty() ? n : static_cast<std::size_t>(std::count(region.begin(), region.end(), 1));
}

bool in_region(const std::vector<std::uint8_t>& region, std::size_t i) { return region.empty() || region[i]; }

// Values outside the region are NaN, so they never fall in a window; the region sets the count.
double fraction_within(const std::vector<double>& values, double centre, double tolerance, std::size_t described) {
  const auto inside = std::count_if(values.begin(), values.end(),
                                    [&](double v) { return std::abs(v - centre) <= tolerance; });
  return static_cast<double>(inside) / described;
}

// The fraction of particles with q6 and q4 within the windows about the given centres and w4 of the
// given sign (CrystalWindows' joint criterion).
double fraction_within_all(const std::vector<double>& q4, const std::vector<double>& w4, const std::vector<double>& q6,
                           double q4_centre, double q6_centre, double w4_sign, const CrystalWindows& windows,
                           std::size_t described) {
  std::size_t inside = 0;
  for (std::size_t i = 0; i < q6.size(); ++i)
    inside += std::abs(q6[i] - q6_centre) <= windows.q6_tolerance && std::abs(q4[i] - q4_centre) <= windows.q4_tolerance &&
              w4[i] * w4_sign > 0;
  return static_cast<double>(inside) / described;
}

}  // namespace

WeightedNeighbourList contact_neighbours(const ContactNetwork& network) {
  const std::size_t n = network.coordination.size();
  WeightedNeighbourList list;
  list.offsets.assign(n + 1, 0);
  for (const Contact& c : network.contacts) {
    if (c.i == c.j) continue;
    ++list.offsets[c.i + 1];
    ++list.offsets[c.j + 1];
  }
  for (std::size_t i = 0; i < n; ++i) list.offsets[i + 1] += list.offsets[i];
  list.neighbours.resize(list.offsets[n]);
  std::vector<std::size_t> filled(list.offsets.begin(), list.offsets.end() - 1);
  for (const Contact& c : network.contacts) {
    if (c.i == c.j) continue;
    list.neighbours[filled[c.i]++] = c.j;
    list.neighbours[filled[c.j]++] = c.i;
  }
  return list;
}

WeightedNeighbourList nearest_neighbours(const Packing& packing, int k) {
  const std::size_t n = packing.size();
  if (k < 1 || static_cast<std::size_t>(k) >= n)
    throw std::invalid_argument("nearest neighbours: k must lie in [1, N - 1], got " + std::to_string(k));
  // Bonds take minimum images along periodic axes only, so only those bound the reach.
  double limit = 0;
  for (int a = 0; a < packing.dimension; ++a) limit += packing.box[a] * packing.box[a];
  limit = std::sqrt(limit);
  for (int a = 0; a < packing.dimension; ++a)
    if (packing.boundary.periodic[a]) limit = std::min(limit, 0.5 * packing.box[a]);
  // A sphere expected to hold 2 k neighbours at the mean density; doubled until every particle has k.
  double cutoff = std::min(limit, std::pow(2.0 * k * packing.box_volume() / (n * ball_volume(packing.dimension, 1.0)),
                                           1.0 / packing.dimension));
  std::vector<std::vector<std::pair<double, std::uint32_t>>> candidates;  // (squared distance, index)
  while (true) {
    candidates.assign(n, {});
    for_each_pair_within(packing, cutoff, [&](std::uint32_t i, std::uint32_t j, const double* separation) {
      double squared = 0;
      for (int a = 0; a < packing.dimension; ++a) squared += separation[a] * separation[a];
      candidates[i].emplace_back(squared, j);
      candidates[j].emplace_back(squared, i);
    });
    const bool enough = std::all_of(candidates.begin(), candidates.end(), [&](const auto& c) { return c.size() >= static_cast<std::size_t>(k); });
    if (enough) break;
    if (cutoff >= limit)
      throw std::invalid_argument("nearest neighbours: the box is too small for " + std::to_string(k) +
                                  " neighbours within half its shortest length");
    cutoff = std::min(limit, 2 * cutoff);
  }

  WeightedNeighbourList list;
  list.offsets.reserve(n + 1);
  list.neighbours.reserve(n * k);
  for (auto& c : candidates) {
    std::partial_sort(c.begin(), c.begin() + k, c.end());
    for (int m = 0; m < k; ++m) list.neighbours.push_back(c[m].second);
    list.offsets.push_back(list.neighbours.size());
  }
  return list;
}

double wigner_3j(int j1, int j2, int j3, int m1, int m2, int m3) {
  if (m1 + m2 + m3 != 0 || std::abs(m1) > j1 || std::abs(m2) > j2 || std::abs(m3) > j3) return 0;
  if (j3 < std::abs(j1 - j2) || j3 > j1 + j2) return 0;
  if (m1 == 0 && m2 == 0 && (j1 + j2 + j3) % 2 != 0) return 0;  // exactly, where the sum would leave round-off
  const auto factorial = [](int k) { return boost::math::factorial<long double>(static_cast<unsigned>(k)); };
  // Racah's sum runs over the k that keep every factorial argument non-negative.
  const int k_min = std::max({0, j2 - j3 - m1, j1 - j3 + m2});
  const int k_max = std::min({j1 + j2 - j3, j1 - m1, j2 + m2});
  long double sum = 0;
  for (int k = k_min; k <= k_max; ++k) {
    const long double term = 1.0L / (factorial(k) * factorial(j3 - j2 + k + m1) * factorial(j3 - j1 + k - m2) *
                                      factorial(j1 + j2 - j3 - k) * factorial(j1 - k - m1) * factorial(j2 - k + m2));
    sum += k % 2 == 0 ? term : -term;
  }
  const long double triangle = factorial(j1 + j2 - j3) * factorial(j1 - j2 + j3) * factorial(-j1 + j2 + j3) /
                               factorial(j1 + j2 + j3 + 1);
  const long double projections = factorial(j1 + m1) * factorial(j1 - m1) * factorial(j2 + m2) * factorial(j2 - m2) *
                                  factorial(j3 + m3) * factorial(j3 - m3);
  const int phase = ((j1 - j2 - m3) % 2 + 2) % 2 == 0 ? 1 : -1;
  return static_cast<double>(phase * std::sqrt(triangle * projections) * sum);
}

const std::vector<double>& BondOrder::local_q(int l) const {
  const auto found = std::find(degrees.begin(), degrees.end(), l);
  if (found == degrees.end()) throw std::invalid_argument("bond order: q_" + std::to_string(l) + " was not computed");
  return q[found - degrees.begin()];
}

const std::vector<double>& BondOrder::local_w(int l) const {
  const auto found = std::find(degrees.begin(), degrees.end(), l);
  if (found == degrees.end()) throw std::invalid_argument("bond order: w_" + std::to_string(l) + " was not computed");
  return w[found - degrees.begin()];
}

BondOrder compute_bond_order(const Packing& packing, const WeightedNeighbourList& neighbours, const BondOrderOptions& options) {
  if (packing.dimension != 3) throw std::invalid_argument("bond order: q_l needs a 3D packing (use psi_6 for disks)");
  check_neighbours(packing, neighbours);
  for (int l : options.degrees)
    if (l < 0 || l > max_degree)
      throw std::invalid_argument("bond order: degrees must lie in [0, 12], got " + std::to_string(l));

  const std::size_t n = packing.size();
  const std::size_t degree_count = options.degrees.size();
  BondOrder result;
  result.degrees = options.degrees;
  result.q.assign(degree_count, std::vector<double>(n, nan));
  result.w.assign(degree_count, std::vector<double>(n, nan));
  std::vector<std::vector<ThreeJTerm>> terms;
  std::vector<std::vector<Complex>> global_qlm;  // [degree][m + l]
  for (int l : options.degrees) {
    terms.push_back(three_j_terms(l));
    global_qlm.emplace_back(2 * l + 1, 0.0);
  }
  std::vector<std::vector<Complex>> qlm = global_qlm;
  double global_weight = 0;

  check_region(options.region, n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!in_region(options.region, i)) continue;
    for (auto& values : qlm) std::fill(values.begin(), values.end(), 0.0);
    const double weight = for_each_bond<3>(packing, neighbours, i, [&](double w, const Eigen::Vector3d& bond) {
      const double theta = std::acos(std::clamp(bond.z() / bond.norm(), -1.0, 1.0));
      const double phi = std::atan2(bond.y(), bond.x());
      for (std::size_t k = 0; k < degree_count; ++k) {
        const int l = options.degrees[k];
        for (int m = 0; m <= l; ++m) {
          const Complex y = w * boost::math::spherical_harmonic(static_cast<unsigned>(l), m, theta, phi, double_precision);
          qlm[k][l + m] += y;
          global_qlm[k][l + m] += y;
          if (m == 0) continue;
          const Complex mirrored = (m % 2 == 0 ? 1.0 : -1.0) * std::conj(y);  // Y_l^-m = (-1)^m conj(Y_l^m)
          qlm[k][l - m] += mirrored;
          global_qlm[k][l - m] += mirrored;
        }
      }
    });
    global_weight += weight;
    if (!(weight > 0)) continue;
    for (std::size_t k = 0; k < degree_count; ++k) {
      for (Complex& q : qlm[k]) q /= weight;
      std::tie(result.q[k][i], result.w[k][i]) = invariants(options.degrees[k], qlm[k], terms[k]);
    }
  }

  for (std::size_t k = 0; k < degree_count; ++k) {
    for (Complex& q : global_qlm[k]) q /= global_weight;
    const auto [q, w] = invariants(options.degrees[k], global_qlm[k], terms[k]);
    result.global_q.push_back(global_weight > 0 ? q : nan);
    result.global_w.push_back(global_weight > 0 ? w : nan);
  }

  const auto six = std::find(options.degrees.begin(), options.degrees.end(), 6);
  const auto four = std::find(options.degrees.begin(), options.degrees.end(), 4);
  result.fcc_fraction = result.hcp_fraction = result.w6_half_point = nan;
  result.fcc_fraction_joint = result.hcp_fraction_joint = nan;
  if (six != options.degrees.end()) {
    const std::vector<double>& q6 = result.q[six - options.degrees.begin()];
    const CrystalWindows& windows = options.windows;
    const std::size_t described = region_size(options.region, n);
    result.fcc_fraction = fraction_within(q6, windows.fcc_q6, windows.q6_tolerance, described);
    result.hcp_fraction = fraction_within(q6, windows.hcp_q6, windows.q6_tolerance, described);
    result.w6_half_point = half_point(result.w[six - options.degrees.begin()]);
    if (four != options.degrees.end()) {
      const std::vector<double>& q4 = result.q[four - options.degrees.begin()];
      const std::vector<double>& w4 = result.w[four - options.degrees.begin()];
      result.fcc_fraction_joint = fraction_within_all(q4, w4, q6, windows.fcc_q4, windows.fcc_q6, -1, windows, described);
      result.hcp_fraction_joint = fraction_within_all(q4, w4, q6, windows.hcp_q4, windows.hcp_q6, +1, windows, described);
    }
  }
  return result;
}

HexaticOrder compute_hexatic_order(const Packing& packing, const WeightedNeighbourList& neighbours, const HexaticOptions& options) {
  if (packing.dimension != 2) throw std::invalid_argument("hexatic order: psi_n needs a 2D packing");
  check_neighbours(packing, neighbours);
  HexaticOrder result;
  result.local.assign(packing.size(), nan);
  Complex sum_of_local = 0;
  std::size_t defined = 0;
  check_region(options.region, packing.size());
  for (std::size_t i = 0; i < packing.size(); ++i) {
    if (!in_region(options.region, i)) continue;
    Complex psi = 0;
    const double weight = for_each_bond<2>(packing, neighbours, i, [&](double w, const Eigen::Vector2d& bond) {
      psi += w * std::polar(1.0, options.symmetry * std::atan2(bond.y(), bond.x()));
    });
    if (!(weight > 0)) continue;
    psi /= weight;
    result.local[i] = std::abs(psi);
    sum_of_local += psi;
    ++defined;
  }
  result.global = defined > 0 ? std::abs(sum_of_local) / defined : nan;
  return result;
}

}  // namespace hardpack
