// Every value checked (issue 12 item 5): each reproducer of the issue, as a user meets it.
// Bad input is "FILE: key.path: reason" with exit 2, before anything is written; never a crash,
// a NaN in the summary, or a run of 0 frames that exits 0.
#include <gtest/gtest.h>

#include "tests/tools/bench_cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tools/lgc-bench/scenario.hpp"

namespace fs = std::filesystem;

namespace {

using Result = bench_test::CliResult;

Result bench(const std::string& args) { return bench_test::bench_cli(args); }

std::string scen(const std::string& name) { return std::string(LGCB_SOURCE_DIR) + "/scenarios/" + name; }
std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// Each test is its own process (gtest_discover_tests), two at once under ctest -j2: the files a
// test writes carry its name, or one test's scenario is another's. They go to the temp
// directory, never to whatever directory the binary was started from (a run from the source
// root once committed them).
std::string own(const std::string& stem) {
  return (fs::temp_directory_path() /
          (std::string("lgcb_") + stem + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name()))
      .string();
}

// A run of `args` into an output folder that holds a finished earlier run (a sentinel
// summary.json): exit 2, `message` on stderr, and the earlier files untouched.
void expect_refused(const std::string& args, const std::string& message) {
  SCOPED_TRACE(args);
  const fs::path out = own("refused_out");
  fs::remove_all(out);
  fs::create_directories(out);
  write_text(out / "summary.json", "{\"earlier\": true}\n");
  write_text(out / "run.lcmlog", "earlier log");
  const Result r = bench("run " + args + " --out " + out.string() + " --quiet");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << "expected: " << message << "\n got: " << r.output;
  EXPECT_EQ(read_text(out / "summary.json"), "{\"earlier\": true}\n") << "a refused run touched the earlier summary";
  EXPECT_EQ(read_text(out / "run.lcmlog"), "earlier log");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++files;
  EXPECT_EQ(files, 2u) << "a refused run wrote into the folder";
}

void expect_file_refused(const std::string& yaml, const std::string& message) {
  const std::string file = own("bad_input") + ".yaml";
  write_text(file, yaml);
  expect_refused(file, file + ": " + message);
}

bench::Scenario parse(const std::string& text, const std::vector<std::string>& sets = {}) {
  return bench::parse_scenario(text, "test.yaml", sets);
}

// The cfg::Error of parsing `text` with `sets`, or a test failure.
cfg::Error parse_error(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse(text, sets);
  } catch (const cfg::Error& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return cfg::Error("", "", "");
}

// --- Finite numbers only ---------------------------------------------------------------------

TEST(BadInput, NanAndInfinityRefusedWithTheirKey) {
  const std::string def = scen("default.yaml");
  expect_refused(def + " --set sim.lem.site.longitude_deg=.nan",
                 "sim.lem.site.longitude_deg: must be a finite number, got '.nan'");
  expect_refused(def + " --set sim.csm.orbit.node_deg=.nan", "sim.csm.orbit.node_deg: must be a finite number, got '.nan'");
  expect_refused(def + " --set sim.csm.orbit.altitude_nm=.inf", "sim.csm.orbit.altitude_nm: must be a finite number, got '.inf'");
  expect_refused(def + " --set sim.lem.mass.ascent_dry_lb=-.inf", "sim.lem.mass.ascent_dry_lb: must be a finite number");
}

// Every numeric value of every shipped scenario, set to NaN, +inf and -inf in turn, is refused
// naming exactly that key: one mechanism in the visitor (sim/core/config.hpp), no per-key list.
// Which keys are numeric comes from the resolved scenario's text, not from the loader.
void collect_numeric_paths(const YAML::Node& n, const std::string& path, std::vector<std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) collect_numeric_paths(kv.second, path.empty() ? kv.first.Scalar() : path + "." + kv.first.Scalar(), out);
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) collect_numeric_paths(n[i], path + "[" + std::to_string(i) + "]", out);
  } else if (n.IsScalar() && n.Tag() != "!") {  // a quoted scalar is a string
    double x = 0;
    if (YAML::convert<double>::decode(n, x)) out.push_back(path);
  }
}

// NaN on every key of every bench scenario; the infinities on every key of the default one.
TEST(BadInput, EveryNumericKeyOfEveryScenarioRefusesNonFinite) {
  std::size_t probed = 0;
  std::vector<fs::path> files;
  for (const char* dir : {"", "r446"})
    for (const auto& entry : fs::directory_iterator(scen(dir)))
      // fig5_7.yaml and fig5_8.yaml are lgc-calc aimpoint inputs, not bench scenarios.
      if (entry.path().extension() == ".yaml" && entry.path().filename() != "fig5_7.yaml" &&
          entry.path().filename() != "fig5_8.yaml")
        files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    bench::Scenario sc = bench::load_scenario(file.string(), {});
    const std::string resolved = bench::dump_scenario(sc);
    const YAML::Node root = YAML::Load(resolved);
    std::vector<std::string> paths;
    collect_numeric_paths(root, "", paths);
    ASSERT_GT(paths.size(), 100u);
    const bool all_values = file.filename() == "default.yaml";
    for (const auto& path : paths)
      for (const char* v : {".nan", ".inf", "-.inf"}) {
        if (!all_values && std::string(v) != ".nan") continue;
        // parse_scenario's two steps (the --set, then the visitor) on a copy of the parsed text.
        YAML::Node probe = YAML::Clone(root);
        try {
          cfg::apply_set(probe, "test.yaml", path + "=" + v);
          bench::Scenario probed_sc;
          cfg::load(probe, "test.yaml", probed_sc);
          ADD_FAILURE() << path << "=" << v << " was accepted";
        } catch (const cfg::Error& e) {
          EXPECT_EQ(e.key_path(), path) << e.what();
        }
        ++probed;
      }
  }
  EXPECT_GT(probed, 2000u);
}

// --- Ranges the code can represent -----------------------------------------------------------

TEST(BadInput, DurationBeyondTheSimClockRefused) {
  // Today 9.3e9 s, .inf and 1e30 ran 0 frames and exited 0 ("ended by duration").
  const std::string def = scen("default.yaml");
  for (const char* d : {"9.3e9", "1e30"})
    expect_refused(def + " --set duration_s=" + d, "duration_s: must be within +-1e9 s");
  expect_refused(def + " --set duration_s=.inf", "duration_s: must be a finite number, got '.inf'");
  // The largest accepted duration still counts its frames right (no wrap to a negative count).
  bench::Scenario sc = parse("duration_s: 1e9\n");
  EXPECT_EQ(sc.frames(), 100'000'000'001);
  EXPECT_EQ(parse_error("{}", {"sequence=[{t_s: 1e10}]"}).key_path(), "sequence[0].t_s");
  EXPECT_EQ(parse_error("{}", {"lem.lgc.gojam_at_s=[1.0, -2e9]"}).key_path(), "lem.lgc.gojam_at_s[1]");
}

TEST(BadInput, FrameCountsAreIntegersInRange) {
  EXPECT_NE(parse_error("{}", {"log.periodic_every_n_frames=99999999999"}).reason().find("expected an integer"), std::string::npos);
  EXPECT_NE(parse_error("{}", {"log.periodic_every_n_frames=1e3"}).reason().find("expected an integer"), std::string::npos);
  EXPECT_EQ(parse_error("{}", {"log.periodic_every_n_frames=0"}).key_path(), "log.periodic_every_n_frames");
}

TEST(BadInput, SeedFlagAndSetAgree) {
  // --seed -1 wrapped to 2^64-1 while --set seed=-1 was refused: both are now the same check.
  const std::string def = scen("default.yaml");
  expect_refused(def + " --seed -1", "seed: expected an integer, got '-1'");
  expect_refused(def + " --set seed=-1", "seed: expected an integer, got '-1'");
  expect_refused(def + " --seed 18446744073709551616", "seed: expected an integer, got '18446744073709551616'");
  expect_refused(def + " --seed 1.5", "seed: expected an integer, got '1.5'");
  // The largest seed is taken as it is, on both ways in.
  EXPECT_EQ(parse("{}", {"seed=18446744073709551615"}).seed, 18446744073709551615ull);
  const Result r = bench("run " + def + " --seed 18446744073709551615 --set duration_s=0.05 --quiet --out seed_max");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(read_text("seed_max/summary.json").find("\"seed\": 18446744073709551615"), std::string::npos);
  // --realtime goes through the scenario's checks too.
  expect_refused(def + " --realtime -1", "realtime: must not be negative");
  expect_refused(def + " --realtime .inf", "realtime: must be a finite number");
}

// --- Channel patterns ------------------------------------------------------------------------

TEST(BadInput, EventChannelPatternsCheckedAtLoad) {
  // A ~100k-character entry overflowed the stack in std::regex (SIGSEGV); `[(]` exited 1 with
  // a bare regex message naming no key.
  expect_file_refused("log: {event_channels: [\"" + std::string(100'000, 'A') + "\"]}\n",
                      "log.event_channels: entry 0 is 100000 characters long; at most 256");
  expect_refused(scen("default.yaml") + " --set 'log.event_channels=[(]'",
                 "log.event_channels: entry 0 '(' is not a valid regular expression");
  expect_refused(scen("default.yaml") + " --set 'log.event_channels=[LEM_IMU, \"(.{1000}){1000}\"]'",
                 "log.event_channels: entry 1 '(.{1000}){1000}' uses a {n} count");
  EXPECT_EQ(parse_error("{}", {"log.event_channels=[\"\"]"}).key_path(), "log.event_channels");
  // The default patterns, and one of every kind the bench's scenarios use, are accepted.
  EXPECT_NO_THROW(parse("{}", {"log.event_channels=[LEM_EFFECTORS, '.*_RR_DATA', '(LEM|CSM)_TRUTH', 'LEM_[A-Z]+']"}));
}

// --- The YAML itself -------------------------------------------------------------------------

TEST(BadInput, DuplicateKeysRefused) {
  // The first value used to win silently.
  expect_file_refused("duration_s: 10\nname: a\nduration_s: 20\n", "duration_s: duplicate key (line 3)");
  EXPECT_EQ(parse_error("sim: {csm: {orbit: {altitude_nm: 60, altitude_nm: 80}}}\n").key_path(), "sim.csm.orbit.altitude_nm");
  EXPECT_EQ(parse_error("sequence: [{t_s: 1, action: stage, t_s: 2}]\n").key_path(), "sequence[0].t_s");
}

TEST(BadInput, EmptyFilesAndExtraDocumentsRefused) {
  // An empty file, or one of only `---`, ran an unnamed default scenario; a second document
  // was ignored.
  expect_file_refused("", "(top level): the file holds no scenario");
  expect_file_refused("---\n", "(top level): the file holds no scenario");
  expect_file_refused("# only a comment\n", "(top level): the file holds no scenario");
  expect_file_refused("name: a\n---\nname: b\n", "(top level): a second YAML document from line 2");
  expect_file_refused("name: a\n---\n", "(top level): a second YAML document");
  expect_file_refused("name: a\n...\nname: b\n", "(top level): a second YAML document from line 3");
  // One document, marked or not, is one.
  EXPECT_EQ(parse("--- {name: a}\n").name, "a");
  EXPECT_EQ(parse("%YAML 1.2\n---\nname: a\n...\n").name, "a");
  // Every default is one explicit `{}` away.
  EXPECT_EQ(parse("{}").name, "unnamed");
}

TEST(BadInput, StrayCommaRefusedNotLoopedOn) {
  // fuzz_scenario (tools/fuzz.sh campaign, 2026-12-22): a file of a stray ',' made yaml-cpp 0.7's
  // LoadAll allocate without end (2 GB in 26 s). The loader no longer calls it.
  expect_file_refused(",\n", "(top level): not valid YAML: its text reads as no value");
  expect_file_refused(", {t_s: 2}\nlog: {}\n", "(top level): not valid YAML");
}

TEST(BadInput, ComplexKeyRefusedNamingTheFile) {
  // Exited 1 with a yaml-cpp message naming no file.
  expect_file_refused("? [a, b]\n: 1\n", "(top level): a key must be a plain name, not a list (line 1)");
  expect_file_refused("sim:\n  ? {x: 1}\n  : 2\n", "sim: a key must be a plain name, not a mapping (line 2)");
}

TEST(BadInput, NonUtf8TextRefusedAtLoad) {
  // Invalid UTF-8 in `name:` let the run complete, then failed writing summary.json (exit 1)
  // and emptied the folder.
  expect_file_refused("name: \"caf\xe9\"\n", "name: is not UTF-8 text (byte 3 of the value)");
  expect_file_refused("name: ok\ndescription: \xc0\xaf\n", "description: is not UTF-8 text (byte 0 of the value)");
  expect_file_refused("name: ok  # \xff\n", "(top level): line 1 is not UTF-8 text");
  EXPECT_EQ(parse_error("{}", {"name=\xed\xa0\x80"}).key_path(), "name");  // a UTF-16 surrogate
  // Well-formed multi-byte text is kept as it is.
  EXPECT_EQ(parse("name: \"Descartes \xc3\xa9\xe2\x80\x94\xf0\x9f\x8c\x95\"\n").name, "Descartes \xc3\xa9\xe2\x80\x94\xf0\x9f\x8c\x95");
}

// fuzz_scenario's smoke (seed 1, 2026-12-25): fig6_18 with its ascent case's phi_ff mutated from
// 153.5 to 306.5 deg loaded, with the arrival time the case derived 6,522 s after ignition, while
// P12 takes 60..5200 s; the resolved scenario it wrote did not load again. What a case derives is
// now checked as a loaded value, the error naming the key and the case.
TEST(BadInput, WhatACaseDerivesIsCheckedAsALoadedValue) {
  const cfg::Error e = parse_error(read_text(scen("r446/fig6_18.yaml")), {"ascent_case.phi_ff_deg=306.5"});
  EXPECT_EQ(e.key_path(), "lem.lgc.ascent.t_arrival_s");
  EXPECT_EQ(e.reason(), "must lie 60..5200 s after t_ignition_nominal_s (guidance clock B19 cs) (the value ascent_case derived)");
  expect_refused(std::string(LGCB_SOURCE_DIR) + "/tests/fuzz/corpus/scenario/regress-ascent-case-arrival-out-of-range.yaml",
                 "lem.lgc.ascent.t_arrival_s: must lie 60..5200 s after");
}

// Every shipped scenario's resolved form (what a run writes beside its results, to rerun it)
// loads again to the same scenario.
TEST(BadInput, EveryResolvedScenarioLoadsAgainToItself) {
  std::size_t n = 0;
  for (const char* dir : {"", "r446"})
    for (const auto& entry : fs::directory_iterator(scen(dir))) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() != ".yaml" || name == "fig5_7.yaml" || name == "fig5_8.yaml") continue;
      SCOPED_TRACE(entry.path().string());
      bench::Scenario sc = bench::load_scenario(entry.path().string(), {});
      const std::string resolved = bench::dump_scenario(sc);
      bench::Scenario again;
      ASSERT_NO_THROW(again = bench::parse_scenario(resolved, "resolved.yaml"));
      EXPECT_EQ(bench::dump_scenario(again), resolved);
      ++n;
    }
  EXPECT_GE(n, 10u);
}

}  // namespace
