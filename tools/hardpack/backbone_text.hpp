#pragma once
// The backbone coordination in the one-line summaries: "NAME 5.9870", or "no backbone" when every
// particle is a rattler (Z' = 2 M' / N' is then 0/0, NaN).
#include <cmath>
#include <cstdio>
#include <string>

#include "analysis/contact_network.hpp"

namespace hardpack::cli {

inline std::string backbone_coordination_text(const ContactNetwork& network, const char* name) {
  if (!std::isfinite(network.backbone_coordination)) return "no backbone";
  char text[64];
  std::snprintf(text, sizeof text, "%s %.4f", name, network.backbone_coordination);
  return text;
}

}  // namespace hardpack::cli
