#include "tools/lgc-bench/scenario.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace bench {

Scenario parse_scenario(const std::string& yaml_text, const std::string& file_name, const std::vector<std::string>& sets) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw cfg::Error(file_name, "", std::string("not valid YAML: ") + e.what());
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw cfg::Error(file_name, "", "a scenario is a mapping of keys");
  for (const auto& s : sets) cfg::apply_set(root, file_name, s);
  Scenario sc;
  cfg::load(root, file_name, sc);
  try {
    ground::apply_ascent_case(sc.ascent_case, sc.sim, sc.lem.lgc, sc.lem.imu.initial_q_sm_to_mci);
  } catch (const std::invalid_argument& e) {
    throw cfg::Error(file_name, "ascent_case", e.what());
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
// else from the source tree, where the shipped ones live (scenarios/terrain/...).
void resolve_data_path(std::string& p, const std::string& file, const std::string& key) {
  namespace fs = std::filesystem;
  if (p.empty() || fs::path(p).is_absolute() || fs::exists(p)) return;
  const fs::path in_tree = fs::path(LGCB_SOURCE_DIR) / p;
  if (!fs::exists(in_tree))
    throw cfg::Error(file, key, "no file '" + p + "' here or in the source tree (" + in_tree.string() + ")");
  p = in_tree.string();
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& sets) {
  std::ifstream in(path);
  if (!in) throw cfg::Error(path, "", "cannot open the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  Scenario sc = parse_scenario(ss.str(), path, sets);
  if (sc.lem.lr.enabled) resolve_data_path(sc.lem.lr.terrain_file, path, "lem.lr.terrain_file");
  return sc;
}

std::string dump_scenario(Scenario& s) { return cfg::dump(s); }

}  // namespace bench
