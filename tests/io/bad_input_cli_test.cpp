// Every example's command line, fed bad input (reliability defects 4, 5, 7, 10 and 12): each case checks the
// exit code, the message, and that the previous outputs in the output directory are byte-identical afterwards (no file
// changed, none added or removed: no temporary left behind). The examples run as child processes, without a shell.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct outcome {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `exe args...` (no shell), its working directory `cwd`, with PATH replaced by `path` if given.
outcome run(const fs::path& exe, const std::vector<std::string>& args, const fs::path& cwd,
            const std::string* path = nullptr) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  std::vector<std::string> env_storage;
  for (char** e = environ; *e; ++e)
    if (!path || std::string(*e).rfind("PATH=", 0) != 0) env_storage.emplace_back(*e);
  if (path) env_storage.push_back("PATH=" + *path);
  std::vector<char*> env, argv{const_cast<char*>(exe.c_str())};
  for (auto& e : env_storage) env.push_back(e.data());
  env.push_back(nullptr);
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  outcome o;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) o.output.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  if (rc != 0) return o;
  int status = 0;
  ::waitpid(pid, &status, 0);
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return o;
}

/// Every file under `dir` (relative name -> content).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::ifstream f(e.path(), std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    files[fs::relative(e.path(), dir).string()] = ss.str();
  }
  return files;
}

struct example {
  std::string name;
  fs::path exe;
  std::vector<std::string> outputs;  ///< the files a run writes into its output directory
  std::vector<std::string> prefix = {};  ///< arguments before `--out` (a subcommand and its deck)
};

const std::vector<example>& examples() {
  static const std::vector<example> all{
      {"vls1",
       LVTRAJ_VLS1_EXE,
       {"vls1.json", "vls1_first_formulation_reading_a.csv", "vls1_first_formulation_reading_b.csv",
        "vls1_second_formulation_reading_a.csv", "vls1_second_formulation_reading_b.csv", "vls1_velocity.png",
        "vls1_altitude.png", "vls1_dynamic_pressure.png"}},
      {"ariane5",
       LVTRAJ_ARIANE5_EXE,
       {"ariane5.json", "ariane5_first_formulation_core_burnout_knot.csv", "ariane5_altitude.png"}},
      {"vls_alfa", LVTRAJ_VLS_ALFA_EXE, {"vls_alfa.json", "vls_1.csv", "vls_alfa_altitude.png"}},
  };
  return all;
}

/// One bad command line: the arguments (after `--out PREVIOUS`, where the previous outputs lie), the exit code,
/// a substring the message must contain and one it must not (the internal name a user never typed).
struct bad_case {
  std::vector<std::string> args;
  int exit_code;
  std::string message;
  std::string absent = {};
  bool single_line = true;  ///< the error is all the run printed: it stopped before any work
};

class BadInput : public ::testing::Test {
 protected:
  fs::path scratch;
  void SetUp() override {
    scratch = fs::temp_directory_path() / ("lvtraj-bad-input-" + std::to_string(::getpid()));
    fs::remove_all(scratch);
    fs::create_directories(scratch);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(scratch / "read-only", fs::perms::owner_all, ec);
    fs::remove_all(scratch, ec);
  }
  /// A directory holding the previous outputs of `ex` (distinct known contents).
  fs::path previous(const example& ex) {
    const fs::path d = scratch / ("previous-" + ex.name);
    fs::create_directories(d);
    for (const auto& f : ex.outputs) std::ofstream(d / f) << "previous " << f << " of a good run\n";
    return d;
  }
  /// Runs `c` on `ex` with `--out` the previous outputs' directory (first: a later `--out` in c.args takes over,
  /// as a repeated option does) and checks the exit code, the message and that the directory is unchanged.
  void check(const example& ex, const bad_case& c, const std::string* path = nullptr) {
    const fs::path dir = previous(ex);
    const auto before = snapshot(dir);
    std::vector<std::string> args = ex.prefix;
    args.insert(args.end(), {"--out", dir.string()});
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto r = run(ex.exe, args, scratch, path);
    std::string shown;
    for (const auto& a : c.args) shown += " '" + a + "'";
    SCOPED_TRACE(ex.name + shown + "\n" + r.output);
    EXPECT_EQ(r.exit_code, c.exit_code);
    EXPECT_NE(r.output.find(c.message), std::string::npos) << "message should contain: " << c.message;
    if (!c.absent.empty()) {
      EXPECT_EQ(r.output.find(c.absent), std::string::npos) << "message names " << c.absent;
    }
    if (c.single_line) {
      EXPECT_EQ(r.output.rfind(ex.name + ": ", 0), 0u) << "the message starts with the program's name";
      EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "nothing but the error";
    }
    EXPECT_EQ(snapshot(dir), before) << "the previous outputs changed";
  }
};

// The cases every example shares: flags, key syntax and number syntax (on the key all three have).
std::vector<bad_case> common_cases(const fs::path& scratch) {
  std::ofstream(scratch / "a-file") << "not a directory\n";
  const std::string number = "target_altitude_km=";
  return {
      {{"--bogus"}, 1, "--bogus"},
      {{"positional"}, 1, "positional"},
      {{"--out"}, 1, "--out"},
      {{"--json"}, 1, "--json"},
      {{"--out", ""}, 1, "--out: expected a directory"},
      {{"--json", ""}, 1, "--json: expected a file path"},
      {{"--no-plots=1"}, 1, "no-plots"},
      {{"--set"}, 1, "--set"},
      {{"--set", "no_equals_sign"}, 1, "--set no_equals_sign: expected key=value"},
      {{"--set", "=5"}, 1, "--set =5: expected key=value"},
      {{"--set", "no_such_key=1"}, 1, "--set no_such_key=1: unknown key"},
      {{"--set", number + "abc"}, 1, "--set target_altitude_km=abc: expected a number > 0"},
      {{"--set", number}, 1, "--set target_altitude_km=: expected a number > 0, got an empty value"},
      {{"--set", number + "1e3abc"}, 1, "--set target_altitude_km=1e3abc: expected a number > 0"},
      {{"--set", number + "0x10"}, 1, "--set target_altitude_km=0x10: expected a number > 0"},
      {{"--set", number + " 500"}, 1, "--set target_altitude_km= 500: expected a number > 0"},
      {{"--set", number + "1e400"}, 1, "--set target_altitude_km=1e400: expected a number > 0 (this one is beyond"},
      {{"--set", number + "1e-320"}, 1, "--set target_altitude_km=1e-320: expected a number > 0 (this one is subnormal"},
      {{"--set", number + "nan"}, 1, "--set target_altitude_km=nan: expected a finite number > 0"},
      {{"--set", number + "inf"}, 1, "--set target_altitude_km=inf: expected a finite number > 0"},
      {{"--set", number + "-500"}, 1, "--set target_altitude_km=-500: expected a number > 0"},
      {{"--set", number + "0"}, 1, "--set target_altitude_km=0: expected a number > 0"},
      {{"--set", number + "400", "--set", number + "300"}, 1, "--set target_altitude_km is given twice"},
      {{"--set", number + "400", "--set", "no_such_key=1"}, 1, "--set no_such_key=1: unknown key"},
      // Unwritable or impossible output paths, found before any work (root may write anywhere but /proc).
      {{"--out", "/proc"}, 1, "cannot write /proc: "},
      {{"--out", "/proc/lvtraj-out"}, 1, "cannot write /proc/lvtraj-out: "},
      {{"--out", (scratch / "a-file" / "sub").string()}, 1, "cannot write " + (scratch / "a-file" / "sub").string()},
      {{"--json", "/proc/lvtraj.json"}, 1, "cannot write /proc/lvtraj.json: "},
      {{"--json", (scratch / "missing" / "x.json").string()}, 1, "no directory " + (scratch / "missing").string()},
      {{"--json", scratch.string()}, 1, "cannot write " + scratch.string() + ": is a directory"},
  };
}

TEST_F(BadInput, EveryExampleRejectsBadFlagsNumbersAndPathsBeforeAnyWork) {
  for (const auto& ex : examples())
    for (const auto& c : common_cases(scratch)) check(ex, c);
}

TEST_F(BadInput, AnUnwritableOutputDirectoryIsFoundBeforeAnyWork) {
  if (::geteuid() == 0) {
    GTEST_SKIP() << "root writes into a read-only directory (the /proc cases cover root)";
  }
  const fs::path ro = scratch / "read-only";
  fs::create_directories(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  for (const auto& ex : examples()) {
    check(ex, {{"--out", ro.string()}, 1, "cannot write " + ro.string() + ": Permission denied"});
    check(ex, {{"--json", (ro / "x.json").string()}, 1, "cannot write " + (ro / "x.json").string()});
  }
}

TEST_F(BadInput, HelpListsTheKeysAndTouchesNothing) {
  for (const auto& ex : examples()) check(ex, {{"--help"}, 0, "--set keys:", {}, false});
}

TEST_F(BadInput, WithoutGnuplotTheFiguresNeedNoPlots) {
  const std::string path = (scratch / "empty-bin").string();
  for (const auto& ex : examples()) check(ex, {{}, 1, "gnuplot is not in PATH"}, &path);
}

// Each example's own keys: ranges, cross-checks and integer syntax, named as the user typed them (defect 10).
TEST_F(BadInput, Vls1KeysAreNamedAsTyped) {
  const auto& ex = examples()[0];
  for (const auto& c : std::vector<bad_case>{
           {{"--set", "vertical_rise_s=100"}, 1, "--set vertical_rise_s=100: expected < stage1.burn_time_s = 62.826",
            "polynomial_pitch"},
           {{"--set", "stage1.burn_time_s=5"}, 1, "vertical_rise_s = 6 (the default) must be < stage1.burn_time_s = 5"},
           {{"--set", "vertical_rise_s=-1"}, 1, "--set vertical_rise_s=-1: expected a number >= 0"},
           {{"--set", "rtol=0"}, 1, "--set rtol=0: expected a number in (0, 1)"},
           {{"--set", "rtol=1e-10", "--set", "rtol=1e-8"}, 1, "--set rtol is given twice"},
           {{"--set", "stage3.dry_mass_kg=-1"}, 1, "--set stage3.dry_mass_kg=-1: expected a number > 0", "element["},
           {{"--set", "stage2.cd_s_m2=-0.1"}, 1, "--set stage2.cd_s_m2=-0.1: expected a number >= 0"},
           {{"--set", "stage4.isp_s=0"}, 1, "--set stage4.isp_s=0: expected a number > 0"},
           {{"--set", "stage1.exit_area_m2=-1"}, 1, "--set stage1.exit_area_m2=-1: expected a number >= 0"},
           {{"--set", "stage1.propellant_kg=1e-320"}, 1, "--set stage1.propellant_kg=1e-320", "engine.mass_flow"},
           {{"--set", "stage5.dry_mass_kg=100"}, 1, "--set stage5.dry_mass_kg=100: unknown key"},
       })
    check(ex, c);
}

TEST_F(BadInput, Ariane5KeysAreNamedAsTyped) {
  const auto& ex = examples()[1];
  for (const auto& c : std::vector<bad_case>{
           {{"--set", "core.isp_sea_level_s=500"}, 1, "--set core.isp_sea_level_s=500: expected <= core.isp_vacuum_s = 439"},
           {{"--set", "vertical_rise_s=200"}, 1, "--set vertical_rise_s=200: expected < the first burnout"},
           {{"--set", "upper.burn_time_s=0"}, 1, "--set upper.burn_time_s=0: expected a number > 0"},
           {{"--set", "boosters.dry_mass_kg=abc"}, 1, "--set boosters.dry_mass_kg=abc: expected a number > 0"},
           {{"--set", "rtol=1e-8"}, 1, "--set rtol=1e-8: unknown key"},
       })
    check(ex, c);
}

TEST_F(BadInput, VlsAlfaIntegersAreIntegers) {
  const auto& ex = examples()[2];
  for (const auto& c : std::vector<bad_case>{
           {{"--set", "threads=1e10"}, 1, "--set threads=1e10: expected an integer in [1, 256]"},
           {{"--set", "threads=2.7"}, 1, "--set threads=2.7: expected an integer in [1, 256]"},
           {{"--set", "threads=0"}, 1, "--set threads=0: expected an integer in [1, 256]"},
           {{"--set", "threads=257"}, 1, "--set threads=257: expected an integer in [1, 256]"},
           {{"--set", "threads=99999999999"}, 1, "--set threads=99999999999: expected an integer in [1, 256]"},
           {{"--set", "threads="}, 1, "--set threads=: expected an integer in [1, 256], got an empty value"},
           {{"--set", "seed=-1"}, 1, "--set seed=-1: expected an integer in [0, 18446744073709551615]"},
           {{"--set", "seed=1.5"}, 1, "--set seed=1.5: expected an integer"},
           {{"--set", "swarm=0"}, 1, "--set swarm=0: expected an integer in [1, 10000]"},
           {{"--set", "iterations=abc"}, 1, "--set iterations=abc: expected an integer in [1, 100000]"},
           {{"--set", "iterations=1e9"}, 1, "--set iterations=1e9: expected an integer in [1, 100000]"},
           {{"--set", "upper_dry_mass_kg=0"}, 1, "--set upper_dry_mass_kg=0: expected a number > 0", "element["},
           {{"--set", "upper_dry_mass_kg=-5"}, 1, "--set upper_dry_mass_kg=-5: expected a number > 0"},
           {{"--set", "threads=2", "--set", "threads=3"}, 1, "--set threads is given twice"},
       })
    check(ex, c);
}

// The design study's keys: integers and the calibration switch named as typed, before any inner solve.
TEST_F(BadInput, L75DesignKeysAreNamedAsTyped) {
  const example ex{"l75_design", LVTRAJ_L75_DESIGN_EXE,
                   {"l75_design.json", "l75_payload_vs_propellant.csv", "l75_payload_grid.csv"}};
  for (const auto& c : std::vector<bad_case>{
           {{"--set", "calibrated=2"}, 1, "--set calibrated=2: expected an integer in [0, 1]"},
           {{"--set", "calibrated=yes"}, 1, "--set calibrated=yes: expected an integer in [0, 1]"},
           {{"--set", "threads=0"}, 1, "--set threads=0: expected an integer in [1, 256]"},
           {{"--set", "swarm=1.5"}, 1, "--set swarm=1.5: expected an integer in [1, 10000]"},
           {{"--set", "grid=1"}, 1, "--set grid=1: expected an integer in [2, 50]"},
           {{"--set", "gradient_iterations=-1"}, 1, "--set gradient_iterations=-1: expected an integer in [0, 100000]"},
           {{"--set", "seed=abc"}, 1, "--set seed=abc: expected an integer"},
           {{"--set", "target_altitude_km=500"}, 1, "--set target_altitude_km=500: unknown key"},
       })
    check(ex, c);
}

// The campaigns' flags: examples/dispersions and `lvtraj dispersions DECK` refuse a sample count, chunk,
// thread count or seed that is not a valid integer, by the flag's name and value, before any work (no nominal
// solve, no checkpoint: the output directory is untouched).
const std::vector<example>& campaigns() {
  static const std::vector<example> all{
      {"dispersions", LVTRAJ_DISPERSIONS_EXE, {"dispersions.csv", "dispersions.json", "dispersions.checkpoint"}},
      {"lvtraj",
       LVTRAJ_LVTRAJ_EXE,
       {"vls_alfa_dispersions.csv", "vls_alfa_dispersions.json", "vls_alfa_dispersions.checkpoint"},
       {"dispersions", std::string(LVTRAJ_SOURCE_DIR) + "/examples/missions/vls_alfa.json"}},
  };
  return all;
}

TEST_F(BadInput, CampaignFlagsAreNamedBeforeAnyWork) {
  for (const auto& ex : campaigns())
    for (const auto& c : std::vector<bad_case>{
             {{"--samples", "0"}, 1, "--samples: Value 0 not in range"},
             {{"--samples", "-5"}, 1, "--samples"},
             {{"--samples", "abc"}, 1, "--samples"},
             {{"--samples", "1.5"}, 1, "--samples"},
             {{"--samples"}, 1, "--samples"},
             {{"--chunk", "0"}, 1, "--chunk: Value 0 not in range"},
             {{"--chunk", "abc"}, 1, "--chunk"},
             {{"--threads", "0"}, 1, "--threads: Value 0 not in range"},
             {{"--threads", "-1"}, 1, "--threads"},
             {{"--seed", "abc"}, 1, "--seed: expected a whole number"},
             {{"--seed", "-1"}, 1, "--seed: expected a whole number"},  // not 2^64 - 1
             {{"--seed", "1e3"}, 1, "--seed: expected a whole number in [0, 18446744073709551615], got \"1e3\""},
             {{"--seed", "18446744073709551616"}, 1, "--seed: expected a whole number"},  // 2^64, not 2^64 - 1
             {{"--abort-after", "-1"}, 1, "--abort-after"},
             {{"--out", ""}, 1, "--out: expected a directory, got an empty value"},
             {{"--bogus"}, 1, "--bogus"},
         })
      check(ex, c);
}

// The previous outputs hold a checkpoint of another campaign (its text is not this campaign's fingerprint): it is
// refused by name after the nominal solve, and nothing is written (the run does not start over it).
TEST_F(BadInput, CampaignRefusesAnotherCampaignsCheckpoint) {
  for (const auto& ex : campaigns()) check(ex, {{"--no-plots", "--samples", "5"}, 1, "belongs to another campaign"});
}

TEST_F(BadInput, CampaignWithoutGnuplotNeedsNoPlots) {
  const std::string path = (scratch / "empty-bin").string();
  for (const auto& ex : campaigns()) check(ex, {{"--samples", "10"}, 1, "gnuplot is not in PATH"}, &path);
}

// `lvtraj dispersions` on a deck that cannot be dispersed: named by its JSON path, before any flight.
TEST_F(BadInput, LvtrajDispersionsRefusesDecksItCannotRun) {
  const auto& lv = campaigns()[1];
  const std::string missions = std::string(LVTRAJ_SOURCE_DIR) + "/examples/missions/";
  example vls1 = lv;
  vls1.prefix = {"dispersions", missions + "vls1.json"};
  check(vls1, {{"--no-plots"}, 1, "dispersions: missing (must be an object"});
  check(lv, {{"--no-plots", "--set", "mission.solver.method=direct"}, 1,
             "mission.solver.method = \"direct\": must be \"hybrid\""});
  check(lv, {{"--no-plots", "--set", "dispersions.stages.upper.isp_relative.three_sigma=-1"}, 1,
             "dispersions.stages.upper.isp_relative.three_sigma = -1: must be in [0, 1)"});
  check(lv, {{"--no-plots", "--set", "vehicle.stages[0].coast_after_s=0", "--set", "vehicle.free_coast_stage=0"}, 1,
             "vehicle.free_coast_stage = 0: must be 2, the restartable last stage"});
  check(lv, {{"--no-plots", "--set",
              "vehicle.booster_groups=[{\"engine_type\": \"solid\", \"dry_mass_kg\": 100, \"propellant_kg\": 1000, "
              "\"engine\": {\"isp_vacuum_s\": 250, \"burn_time_s\": 30}, \"count\": 2}]"},
             1, "vehicle.booster_groups: 1 group(s) (must be absent or empty: lvtraj dispersions does not model booster dispersions)"});
}

// Defect 12: an optimisation that ends "evaluation_failed" prints no payload (before: the initial guess), names
// the cause, exits 2 and writes nothing. A VLS-1 first stage with Isp 50 s cannot lift off: every flight from the
// start point falls back, so all five optimisations fail at once (no optimisation work).
TEST_F(BadInput, EvaluationFailedPrintsNoPayloadAndWritesNothing) {
  const auto& vls1 = examples()[0];
  check(vls1, {{"--set", "stage1.isp_s=50"}, 2, "no payload: evaluation_failed: the flight ends in ground impact at t =",
               "270.50", false});
  // Overrides are echoed at full precision (before: %f, so 50.000000001 showed as 50.000000).
  check(vls1, {{"--set", "stage1.isp_s=50.000000001"}, 2, "Inputs changed on the command line: stage1.isp_s = 50.000000001",
               {}, false});
  const auto& a5 = examples()[1];
  check(a5, {{"--set", "boosters.isp_vacuum_s=30", "--set", "boosters.isp_sea_level_s=20"}, 2,
             "no payload: evaluation_failed: the flight ends in ground impact at t =", {}, false});
}

// Defect 5: a JSON path that fails on writing (/dev/full) is a named error after the work, and the files of the
// run (already computed) are not put in place: the previous CSVs stay.
TEST_F(BadInput, JsonToAFullDeviceFailsAndKeepsThePreviousFiles) {
  check(examples()[0], {{"--no-plots", "--json", "/dev/full"}, 1, "cannot write /dev/full: write failed", {}, false});
  EXPECT_TRUE(fs::is_character_file("/dev/full")) << "a device is written in place, never renamed over";
}

// Defect 4: a failed plot is an error naming gnuplot and the figure, never "wrote ...png", and nothing is put in
// place. The fake gnuplot fails as a real one does on a bad script.
TEST_F(BadInput, AFailedPlotIsAnErrorAndKeepsThePreviousFiles) {
  const fs::path bin = scratch / "failing-bin";
  fs::create_directories(bin);
  std::ofstream(bin / "gnuplot") << "#!/bin/sh\nexit 3\n";
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  const std::string path = bin.string();
  const auto& vls1 = examples()[0];
  check(vls1, {{}, 1, "gnuplot failed (exit status 3) drawing ", "wrote", false}, &path);
}

// Defect 4: paths never reach a shell. The quote-laden directory name is an ordinary directory.
TEST_F(BadInput, AnOutputPathCannotInjectShellCommands) {
  const std::string evil = "x';touch INJECTED;'";
  const auto r = run(examples()[0].exe, {"--out", evil}, scratch);
  SCOPED_TRACE(r.output);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_FALSE(fs::exists(scratch / "INJECTED"));
  EXPECT_FALSE(fs::exists(scratch / "x'" / "INJECTED"));
  for (const auto& f : examples()[0].outputs) EXPECT_GT(fs::file_size(scratch / evil / f), 1000u) << f;
  const auto files = snapshot(scratch / evil);
  EXPECT_EQ(files.size(), examples()[0].outputs.size()) << "no temporary or script left behind";
}

}  // namespace
