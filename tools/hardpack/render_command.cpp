// hardpack render: a picture of a packing (2D: disks with contacts, rattlers and the box; 3D: a
// shaded projection and a mid-plane slice) or a contact sheet of an enumeration's distinct packings.
// The contacts and rattlers come from lib/analysis; matplotlib draws them, through
// tools/render_packing.py, which gets them in a temporary JSON file.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "analysis/contact_network.hpp"
#include "analysis/packing_metrics.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "interop/format_dispatch.hpp"
#include "io/output_claim.hpp"
#include "io/packing_json.hpp"
#include "python_scripts.hpp"
#include "render_colouring.hpp"
#include "render_shapes.hpp"
#include "scene/scene.hpp"

namespace hardpack::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct RenderOptions {
  std::string input, output;
  std::optional<PackingFormat> from;
  std::optional<double> contact_tolerance;  // given: it overrides the file's (choose_contact_tolerance)
  std::optional<std::string> view;  // 3D: projection, slice or both; by default both (shapes: projection)
  std::size_t max_panels = 64;      // contact sheet: the most frequent classes
  std::optional<ColourBy> colour_by;  // none: size and rattler shades
};

RenderOptions parse(const Arguments& args) {
  RenderOptions o;
  CommandLine line("render");
  line.describe("2D: disks (or the particles' shapes) with their contacts and rattlers; 3D: a shaded projection and a "
                "mid-plane slice (shapes: their projection only); an "
                "enumeration result: a contact sheet of its most frequent distinct packings. Needs python3-matplotlib.");
  line.argument({.name = "PACKING", .help = "a packing in any format convert reads, or an enumeration result",
                 .set = store(o.input)});
  line.option({.name = "--output", .alias = "-o", .value = "PICTURE.png", .help = "the picture (.png, .pdf or .svg)",
               .required = true, .set = store(o.output)});
  line.option({.name = "--from", .value = "FMT", .help = "the input format (as convert --from)",
               .default_shown = "by the extension",
               .set = [&](const std::string& v) { o.from = packing_format_named(v); }});
  const Choices<std::string> views = {{"projection", "projection"}, {"slice", "slice"}, {"both", "both"}};
  line.option({.name = "--view", .value = choice_placeholder(choice_names(views)), .help = "what a 3D picture shows",
               .default_shown = "both (shapes: projection)", .set = [&](const std::string& v) { o.view = choice_value(v, views); }});
  line.option({.name = "--contact-tolerance", .value = "X",
               .help = "relative gap of a contact",
               .default_shown = "the packing file's metrics.contact_tolerance, else the rule from its metrics.reduced_pressure, "
                                "else " + shown(default_contact_tolerance),
               .set = [&](const std::string& v) { o.contact_tolerance = number_value(v, positive); }});
  line.option({.name = "--color-by", .value = choice_placeholder(choice_names(colour_choices())),
               .help = "colour particles by local q6 (12 nearest), local phi (Voronoi), triclinic degrees of freedom, "
                       "backbone/rattler, or draw the contacts by force",
               .default_shown = "size and rattler shades",
               .set = [&](const std::string& v) { o.colour_by = choice_value(v, colour_choices()); }});
  line.option({.name = "--max-panels", .value = "K", .help = "contact sheet: the K most frequent classes",
               .default_shown = std::to_string(o.max_panels),
               .set = [&](const std::string& v) { o.max_panels = static_cast<std::size_t>(integer_value(v, 1)); }});
  line.parse(args);
  const std::string extension = fs::path(o.output).extension().string();
  if (extension != ".png" && extension != ".pdf" && extension != ".svg")
    throw ValidationError(o.output + ": the picture must be .png, .pdf or .svg");
  return o;
}

// What the script draws of one packing: its particles, its contacts (i, j), its rattlers, and what
// --color-by colours them by (document: the packing's file, for its contact_forces).
json panel_of(const Packing& packing, double contact_tolerance, const std::string& title, const RenderOptions& o,
              const json& document) {
  const ContactNetwork network = compute_contact_network(packing, {contact_tolerance});
  json contacts = json::array();
  for (const Contact& c : network.contacts) contacts.push_back({c.i, c.j});
  char caption[160];
  std::snprintf(caption, sizeof caption, "N = %zu, phi = %.4f, Z' = %.3f, rattlers = %zu", packing.size(),
                packing.packing_fraction(), network.backbone_coordination, network.rattlers);
  json positions = json::array();
  for (std::size_t i = 0; i < packing.size(); ++i)
    positions.push_back(std::vector<double>(packing.position(i), packing.position(i) + packing.dimension));
  json panel = {{"title", title},       {"caption", caption},     {"dimension", packing.dimension},
                {"box", packing.box},   {"positions", positions}, {"radii", packing.radii},
                {"contacts", contacts}, {"rattler", network.rattler}};
  if (o.colour_by) add_colouring(panel, *o.colour_by, packing, document, network);
  if (!packing.shape.is_sphere() && packing.dimension == 3 && o.view && *o.view != "projection")
    throw ValidationError("--view " + *o.view + ": " + shape_kind_name(packing.shape.kind) +
                          " particles are drawn as seen along z only (--view projection)");
  add_shape_outlines(panel, packing);
  return panel;
}

double tolerance_of(const json& document, std::optional<double> given) {
  return choose_contact_tolerance(document, given, "--contact-tolerance").value;
}

// A frequency as a percentage to one decimal; a rare class that would print as 0.0 % reads "< 0.1 %".
std::string percentage(double frequency) {
  char text[32];
  if (frequency > 0 && frequency < 0.0005) return "< 0.1 %";
  std::snprintf(text, sizeof text, "%.1f %%", 100 * frequency);
  return text;
}

// The panels of an enumeration result: its most frequent distinct packings.
json enumeration_panels(const json& document, const RenderOptions& o) {
  std::vector<json> classes = document.at("classes").get<std::vector<json>>();
  std::stable_sort(classes.begin(), classes.end(),
                   [](const json& a, const json& b) { return a.at("count").get<std::size_t>() > b.at("count").get<std::size_t>(); });
  if (classes.size() > o.max_panels) classes.resize(o.max_panels);
  // The most frequent ones, drawn in the result file's order, so that class numbers read as there.
  std::ranges::sort(classes, {}, [](const json& c) { return c.at("index").get<std::size_t>(); });
  json panels = json::array();
  for (const json& c : classes) {
    const json& representative = c.at("representative");
    char title[160];
    std::snprintf(title, sizeof title, "class %zu: %zu trials (%s), %s", c.at("index").get<std::size_t>(),
                  c.at("count").get<std::size_t>(), percentage(c.at("frequency").get<double>()).c_str(),
                  c.at("stability").get<std::string>().c_str());
    panels.push_back(
        panel_of(packing_from_json(representative), tolerance_of(representative, o.contact_tolerance), title, o, representative));
  }
  return panels;
}

json render_spec(const RenderOptions& o) {
  const PackingFormat format = o.from ? *o.from : packing_format_of_path(o.input);
  const std::string name = fs::path(o.input).filename().string();
  json spec = {{"view", o.view.value_or("both")}, {"title", name}};
  if (format != PackingFormat::json) {
    ImportedPacking imported = import_packing(o.input, format, {});
    spec["panels"] = json::array({panel_of(imported.packing, tolerance_of(json::object(), o.contact_tolerance), "", o, json::object())});
    return spec;
  }
  const json document = load_json(o.input);
  try {
    if (document.is_object() && document.value("format", "") == "hardpack-enumeration") {
      spec["panels"] = enumeration_panels(document, o);
      spec["title"] = name + ": " + std::to_string(document.at("distinct_packings").get<std::size_t>()) +
                      " distinct packings in " + std::to_string(document.at("trials_run").get<std::size_t>()) + " trials";
    } else {
      spec["panels"] = json::array({panel_of(packing_from_json(document), tolerance_of(document, o.contact_tolerance), "", o, document)});
    }
  } catch (const json::exception& e) {
    throw ValidationError(o.input + ": " + e.what());
  } catch (const ValidationError& e) {
    throw ValidationError(o.input + ": " + e.what());
  }
  return spec;
}

}  // namespace

int render(const Arguments& args) {
  const RenderOptions o = parse(args);
  const OutputClaim claim({o.input}, {o.output});
  const json spec = render_spec(o);
  draw_with_python_script(find_python_script("render_packing.py", "HARDPACK_RENDER_SCRIPT"), spec, o.output);
  std::fprintf(stderr, "hardpack render: %zu panel(s) drawn into %s\n", spec.at("panels").size(), o.output.c_str());
  return 0;
}

}  // namespace hardpack::cli
