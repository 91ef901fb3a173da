#include "tools/lgc-bench/scenario.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "radar_model/terrain_coverage.hpp"
#include "sim/core/config_check.hpp"
#include "sim/core/units.hpp"
#include "sim/truth/moon.hpp"

namespace bench {

namespace {

// The line (1-based) at which a second YAML document starts, or 0 if the text holds one. The
// documents are told apart by their markers ('---' or '...' at the start of a line, then a blank,
// a comment or the end of the line), not by YAML::LoadAll: yaml-cpp 0.7 (Debian 12's) never
// returns from LoadAll on some malformed text, allocating until the memory is gone (a stray ','
// at the top level: jbeder/yaml-cpp issue 1040, fixed upstream after 0.7; found by fuzz_scenario).
int second_document_line(const std::string& text) {
  bool content = false, ended = false;
  int n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto is_marker = [&line](const char* m) {
      return line.rfind(m, 0) == 0 && (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '#');
    };
    const auto has_content = [](const std::string& t) {
      const auto i = t.find_first_not_of(" \t");
      return i != std::string::npos && t[i] != '#';
    };
    if (is_marker("---")) {
      if (content || ended) return n;
      content = has_content(line.substr(3));
    } else if (is_marker("...")) {
      ended = content || ended;
    } else if (!content && !ended && line.rfind('%', 0) == 0) {
      continue;  // a directive before the document
    } else if (has_content(line)) {
      if (ended) return n;
      content = true;
    }
  }
  return 0;
}

// The file as one YAML document holding a mapping. An empty file (or a bare `---`) is refused,
// not read as every default: a truncated or mistyped path must not run an unnamed scenario.
// A second document is refused too, since only the first would be read.
YAML::Node read_document(const std::string& yaml_text, const std::string& file_name) {
  if (const int line = second_document_line(yaml_text))
    throw cfg::Error(file_name, "", "a second YAML document from line " + std::to_string(line) + " (a '---' or '...' line ends the first): a scenario file holds one");
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw cfg::Error(file_name, "", std::string("not valid YAML: ") + e.what());
  }
  if (!doc || doc.IsNull()) {
    std::istringstream in(yaml_text);
    for (std::string line; std::getline(in, line);) {
      const auto i = line.find_first_not_of(" \t\r");
      if (i != std::string::npos && line[i] != '#' && line.rfind("---", 0) != 0 && line.rfind("...", 0) != 0)
        throw cfg::Error(file_name, "", "not valid YAML: its text reads as no value (a stray ',' or other token outside any collection?)");
    }
    throw cfg::Error(file_name, "", "the file holds no scenario (write {} for every default)");
  }
  if (!doc.IsMap()) throw cfg::Error(file_name, "", "a scenario is a mapping of keys");
  return doc;
}

// YAML is UTF-8 text. yaml-cpp passes any byte through, so the loader checks every string it
// reads (naming its key); this catches what is left, a stray byte in a comment or a key.
void check_utf8(const std::string& yaml_text, const std::string& file_name) {
  const std::size_t at = cfg::detail::invalid_utf8_at(yaml_text);
  if (at == std::string::npos) return;
  const auto line = 1 + std::count(yaml_text.begin(), yaml_text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  throw cfg::Error(file_name, "", "line " + std::to_string(line) + " is not UTF-8 text (byte " + std::to_string(at) + ")");
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name, const std::vector<std::string>& sets) {
  YAML::Node root = read_document(yaml_text, file_name);
  Scenario sc;
  try {
    for (const auto& s : sets) cfg::apply_set(root, file_name, s);
    cfg::load(root, file_name, sc);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's own errors name no file: every one reaching here is still bad input.
    throw cfg::Error(file_name, "", std::string("not a readable scenario: ") + e.what());
  }
  check_utf8(yaml_text, file_name);
  try {
    ground::apply_ascent_case(sc.ascent_case, sc.sim, sc.lem.lgc, sc.lem.imu.initial_q_sm_to_mci);
  } catch (const std::invalid_argument& e) {
    throw cfg::Error(file_name, "ascent_case", e.what());
  }
  try {
    ground::apply_descent_case(sc.descent_case, sc.sim, sc.lem.lgc, sc.lem.imu.initial_q_sm_to_mci);
  } catch (const std::invalid_argument& e) {
    // The message starts with the key it names: a sim key the case reads, or a case field.
    const std::string msg = e.what();
    const auto colon = msg.find(": ");
    if (colon == std::string::npos) throw cfg::Error(file_name, "descent_case", msg);
    const std::string key = msg.substr(0, colon);
    throw cfg::Error(file_name, key.rfind("sim.", 0) == 0 ? key : "descent_case." + key, msg.substr(colon + 2));
  }
  // The descent case places the site: the landing radar's terrain is laid out about the same point.
  if (sc.descent_case.enabled) {
    sc.lem.lr.site.latitude_deg = sc.sim.lem.site.latitude_deg;
    sc.lem.lr.site.longitude_deg = sc.sim.lem.site.longitude_deg;
    sc.lem.lr.site.radius_m = sim::moon_profile(sc.sim.profile).radius_m + sc.sim.lem.site.altitude_ft * sim::units::kFtToM;
  }
  // What the cases derived (an arrival time, a site, an orbit) held to the checks of a loaded
  // value (config_check.hpp), so that the resolved scenario loads again.
  if (sc.ascent_case.enabled || sc.descent_case.enabled) {
    try {
      cfg::check(sc, file_name);
    } catch (const cfg::Error& e) {
      const char* which = sc.ascent_case.enabled ? "ascent_case" : "descent_case";
      throw cfg::Error(file_name, e.key_path(), e.reason() + std::string(" (the value ") + which + " derived)");
    }
  }
  // Cross-field checks that need the lunar profile (an orbit below the surface, ...).
  try {
    sim::validate(sc.sim, "sim");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    const auto colon = msg.find(": ");
    if (colon == std::string::npos) throw cfg::Error(file_name, "sim", msg);
    throw cfg::Error(file_name, msg.substr(0, colon), msg.substr(colon + 2));
  }
  return sc;
}

namespace {

// A relative data path (a terrain mesh) is taken from the working directory if it is there,
// else from the source tree, where the shipped ones live (scenarios/terrain/...), else from the
// build tree, where the ones built with the tree live (terrain/cratered_track.ply).
void resolve_data_path(std::string& p, const std::string& file, const std::string& key) {
  namespace fs = std::filesystem;
  if (p.empty() || fs::path(p).is_absolute() || fs::exists(p)) return;
  const fs::path in_tree = fs::path(LGCB_SOURCE_DIR) / p;
  const fs::path in_build = fs::path(LGCB_BINARY_DIR) / p;
  if (fs::exists(in_tree)) {
    p = in_tree.string();
  } else if (fs::exists(in_build)) {
    p = in_build.string();
  } else {
    throw cfg::Error(file, key, "no file '" + p + "' here, in the source tree (" + in_tree.string() + ") or in the build tree (" + in_build.string() + ")");
  }
}

// The landing radar's mesh must lie under the landing site (sim.lem.site, placed in the radar's
// ENU frame, which is laid out about lem.lr.site) and kLrSiteMarginM about it: beyond the mesh
// the radar sees the reference sphere, so a mesh about the wrong point, a small one or a radar
// site that is not the landing site would fly the landing on a sphere without a word. The mesh
// is read here once; the radar shares it (radar::Terrain::load_shared).
//
// 1 km: the LEM touches down within 1,000 ft (305 m) of the site (issue 14), and below 300 ft of
// slant range the altimeter meets the ground within 123 m of the site (descent_cratered, 360 ft
// from it at touchdown: tests/acceptance/test_lgc_landing_terrain.cpp), so with 1 km the LGC's
// last LR updates fall on the mesh even for a landing at the tolerance's edge. The shipped meshes
// cover 3 km about the site. A scenario that reads the LR further out (the braking phase) needs a
// mesh along the track (lgcb-terrain --extent-m; descent_cratered's test checks every reading).
constexpr double kLrSiteMarginM = 1000.0;

void check_terrain_covers_site(const Scenario& sc, const std::string& file) {
  const radar::LrConfig& lr = sc.lem.lr;
  std::shared_ptr<const radar::Terrain> terrain;
  try {
    terrain = radar::Terrain::load_shared(lr.terrain_file, lr.site.radius_m);
  } catch (const radar::MeshError& e) {
    throw cfg::Error(file, "lem.lr.terrain_file", e.what());
  }
  const radar::SiteFrame frame(lr.site, lr.moon);
  radar::SiteConfig landing = lr.site;
  landing.latitude_deg = sc.sim.lem.site.latitude_deg;
  landing.longitude_deg = sc.sim.lem.site.longitude_deg;
  const Eigen::Vector3d p = frame.enu_from_fixed() * (radar::SiteFrame(landing, lr.moon).origin_fixed_m() - frame.origin_fixed_m());
  const auto miss = radar::first_uncovered(*terrain, p.head<2>(), kLrSiteMarginM);
  if (!miss) return;
  char at[320];
  std::snprintf(at, sizeof at,
                "the mesh covers %s about lem.lr.site (%.6f, %.6f deg), but the landing site sim.lem.site (%.6f, %.6f "
                "deg) is at x %.0f m, y %.0f m in it, and the mesh must lie under it and %.0f m about it: none "
                "under x %.0f m, y %.0f m (beyond the mesh the radar sees the reference sphere)",
                radar::extent_text(*terrain).c_str(), lr.site.latitude_deg, lr.site.longitude_deg,
                sc.sim.lem.site.latitude_deg, sc.sim.lem.site.longitude_deg, p.x(), p.y(), kLrSiteMarginM, miss->x(),
                miss->y());
  throw cfg::Error(file, "lem.lr.terrain_file", at);
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& sets) {
  std::ifstream in(path);
  if (!in) throw cfg::Error(path, "", "cannot open the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  Scenario sc = parse_scenario(ss.str(), path, sets);
  if (sc.lem.lr.enabled) {
    resolve_data_path(sc.lem.lr.terrain_file, path, "lem.lr.terrain_file");
    check_terrain_covers_site(sc, path);
  }
  return sc;
}

std::string dump_scenario(Scenario& s) { return cfg::dump(s); }

}  // namespace bench
