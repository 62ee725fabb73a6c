#pragma once
// Is this packing jammed? The certificate combines the contact network (backbone and rattlers), the
// force balance of the backbone and the collective-jamming test, and gives a verdict:
//   jammed                     the backbone's contact forces balance (residual per contact below
//                              force_tolerance) and no backbone particle can move by the
//                              displacement bound;
//   jammed except K particles  forces balance and K backbone particles, at most
//                              max_unjammed_fraction of the backbone, can move: they belong to
//                              floppy motions that the d + 1 rattler rule does not catch;
//   not jammed                 an empty backbone, unbalanced forces, or more unjammed particles;
//   undecided                  linear_programs off, and the linear algebra could not decide.
//
// Both questions are first put to linear algebra (contact_rigidity.hpp): one factorisation of the
// backbone's contact network says whether it is rigid and gives a self-stress. When that stress is
// non-negative and balances, it is the force balance; when it loads every contact (above
// positive_force) and the network is rigid, it proves the backbone jammed with the contacts taken
// as closed. When the program had to find the forces and left contacts unloaded (a hyperstatic
// network's vertex solution), the loaded contacts alone are factorised again for the proof.
// The proof is rigorous for the contacts taken as closed, given a stress margin below 1 (the forces'
// residual too small to hide a motion; see stress_margin). It answers the linear program's question,
// which uses the actual gaps h, when they are far below its displacement bound D: a gap lets the
// network move by about h / sqrt(lambda_min) (its softest mode), and the proof is used only while
// that estimate, the "gap motion" (h_max / D) / sqrt(lambda_min), stays below the unjammed fraction
// of D. The estimate is first-order, not a bound: a rigorous bound through the stress is ~1e7
// looser at N = 1000 and would reject every packing; the tests check that the programs agree.
// A network that is not rigid is put to linear algebra too (floppy_motion.hpp): random floppy
// motions that close no pair are feasible points of the collective program, and when they move more
// than max_unjammed_fraction of the backbone (by more than 1e-3 of the bound) the packing is not
// jammed, decided without a program (the force program is then not solved either: a packing that is
// not jammed has no jamming forces to report; forces_csv writes NaN). Otherwise (fewer moved, a
// stress not positive everywhere, wide gaps, or linear_algebra_first off) the linear programs run,
// and the collective one finds the particles that can move; the particles the floppy motions moved
// are added to them, so that the verdict never contradicts a motion found.
// Measured, 3D N = 1000 from the default finish: lambda_min = 6.6e-7, gap motion 1e-5, stress margin
// 9e-4; 0.14 s against 3.5 s for the programs.
// Tolerances: see collective_jamming.hpp (displacement bound, threshold) and sparse_lp.hpp (CLP).
#include <cstddef>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/contact_network.hpp"
#include "certify/collective_jamming.hpp"
#include "certify/contact_rigidity.hpp"
#include "certify/floppy_motion.hpp"
#include "certify/force_balance.hpp"
#include "core/packing.hpp"

namespace hardpack {

// Up to this many particles `generate` and `analyze` certify by default: the linear programs take
// ~5 s at N = 1000 and grow faster than N. Up to the second number they certify by linear algebra
// alone (seconds at N = 1e4), and a packing it cannot decide is "undecided".
inline constexpr std::size_t certify_by_default_up_to = 2000;
inline constexpr std::size_t certify_by_linear_algebra_up_to = 10000;

struct JammingCertificateOptions {
  double contact_tolerance = default_contact_tolerance;  // relative gap of a contact (packing_metrics.hpp's rule)
  double force_tolerance = 1e-6;        // largest residual per contact, in mean forces, of a balanced backbone
  double max_unjammed_fraction = 0.01;  // of the backbone, for "jammed except K particles"
  bool linear_algebra_first = true;     // try the rigidity factorisation before the linear programs
  bool linear_programs = true;          // false: the linear algebra alone (what it cannot decide is undecided)
  double positive_force = 1e-6;         // in mean forces: the proof needs every contact to carry more
  ForceBalanceOptions force;
  ContactRigidityOptions rigidity;
  FloppyMotionOptions floppy;
  CollectiveJammingOptions collective;
};

enum class JammingVerdict { jammed, jammed_except, not_jammed, undecided };

// The load the balanced forces put on one wall (packings with walls): its backbone contacts, the sum
// of their forces (in mean forces: the total normal force, every wall force being normal), the wall's
// area (length in 2D: a plane's, the product of the other box lengths, or pi R^2 for a cylinder's
// floor and lid; the container's side, 2 pi R L_axis for a cylinder, 4 pi R^2 for a sphere, 2 pi R
// for a disk) and the mean wall pressure, their ratio.
struct WallLoad {
  int wall = 0;
  std::size_t contacts = 0;
  double total_force = 0, area = 0, pressure = 0;
};

struct JammingCertificate {
  JammingVerdict verdict = JammingVerdict::not_jammed;
  std::string verdict_text;  // "jammed", "jammed except K particles", "not jammed", "undecided"
  std::string reason;        // the numbers behind a verdict other than "jammed"
  bool forces_balanced = false;
  bool collectively_jammed = false;  // no unjammed backbone particle
  std::string collective_method;     // "rigidity", "floppy_motion", "linear_program", or "none" (undecided)
  JammingCertificateOptions options;
  ContactNetwork network;
  ForceBalance force_balance;
  ContactRigidity rigidity;          // of the contacts the proof rests on (not run: contacts = 0)
  bool rigidity_of_loaded_contacts = false;  // factorised again on the contacts the program's forces load
  // sqrt(m) |R^T f| / (f_min sqrt(lambda_min)) over the m contacts of the proof: below 1, the
  // forces' residual cannot hide a motion (the proof is rigorous for the closed contacts).
  double stress_margin = std::numeric_limits<double>::quiet_NaN();
  double gap_motion = std::numeric_limits<double>::quiet_NaN();  // (h_max / D) / sqrt(lambda_min), when rigid
  FloppyMotions floppy;              // when the network is not rigid (else not run: objectives = 0)
  CollectiveJamming collective;      // what decided: the program, the floppy motions, or nothing (rigidity)
  std::vector<WallLoad> wall_loads;  // per wall with a backbone contact, in wall id order, when the forces balance
  double network_seconds = 0, total_seconds = 0;
};

// Throws Interrupted (core/interrupt.hpp) once an interrupt is requested: a certificate is whole or
// absent, never a verdict from a program stopped early.
// Throws std::invalid_argument when a pair overlaps by more than the contact tolerance (relative gap
// below -|contact_tolerance|): the certificate is for hard particles, and says why it does not apply.
JammingCertificate certify_jamming(const Packing& packing, const JammingCertificateOptions& options = {});

// The certificate as a JSON object: verdict, counts, tolerances, timings, the unjammed particles,
// P(f / <f>) and, with walls, the wall loads. Per-contact forces are left to forces_csv (they are as
// many as the contacts).
nlohmann::json certificate_to_json(const JammingCertificate& certificate);

// "i,j,gap,force" per backbone contact, forces in units of the mean force; a wall contact's j is the
// wall's name (core/boundary.hpp: x_low, ..., container).
std::string forces_csv(const JammingCertificate& certificate);

}  // namespace hardpack
