#pragma once
// The JSON packing file, hardpack's contract with other codes (format "hardpack-packing", version 1).
#include <string>

#include <nlohmann/json.hpp>

#include "core/json_file.hpp"  // load_json, which every reader of JSON files uses
#include "core/packing.hpp"

namespace hardpack {

// The document's "format", "version", "dimension", "box" (lengths, periodic per axis) and
// "particles" members, "container" when there is one (core/boundary_json.hpp), and "shape" with
// particles.orientations when the particles are not spheres (none for spheres); callers add
// "scene", "metrics", "contacts" and "provenance".
nlohmann::json packing_to_json(const Packing& packing);

// How far from 1 the norm of a quaternion in particles.orientations may be: 17 significant digits
// round-trip a normalised one within 1e-16; converted files may carry fewer digits.
inline constexpr double orientation_norm_tolerance = 1e-9;

// Reads a packing document, validating it: wrong format or version, missing or mistyped fields, a
// dimension other than 2 or 3, box lengths <= 0, a container that check_boundary refuses, N = 0,
// radii <= 0, non-finite numbers, positions outside [0, L) (along a walled axis [0, L]), a particle
// through a wall by more than the document's optional "wall_overlap_tolerance" of its radius
// (relative gap below minus it; at least and by default box_fit_round_off: hard particles; convert
// writes it for packings relaxed with soft contacts) and a particle wider than a periodic
// box length (core/box_fit.hpp), an unknown shape and orientations of the wrong count or width or
// non-unit quaternions are rejected with a ValidationError naming the field. Files written
// before walls (every axis periodic, no container) read as before.
Packing packing_from_json(const nlohmann::json& document);

// A packing file as read (load_json): its whole document, with the members callers added (metrics,
// scene), and the packing validated from it. Every error names the file.
struct PackingDocument {
  nlohmann::json document;
  Packing packing;
};
PackingDocument load_packing_document(const std::string& path);
Packing load_packing(const std::string& path);

// Serialises with enough digits to round-trip every double and writes atomically.
void save_json(const std::string& path, const nlohmann::json& document);

}  // namespace hardpack
