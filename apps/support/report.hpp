#pragma once
// Shared by the examples and the `lvtraj` command (not part of the header-only library; its non-template parts are
// compiled once, in report.cpp, the library lvtraj_report): the command line (CLI11, Debian libcli11-dev) and
// its `--set key=value` overrides, each checked before any work; CSV, JSON and PNG outputs written all-or-nothing
// (lvtraj::io::staged_outputs); figures drawn by gnuplot (Debian gnuplot-nox, pngcairo terminal) run without a
// shell, its script on standard input and every path an argument (ARG1..ARG9), never part of a command line.
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <lvtraj/core/error.hpp>
#include <lvtraj/io/output_files.hpp>
#include <lvtraj/io/trajectory_csv.hpp>
#include <lvtraj/mission/max_payload.hpp>
#include <lvtraj/simulate/result.hpp>
#include <lvtraj/vehicle/elements.hpp>

extern char** environ;

namespace example {

/// A bad command line: what() names the option or key, the value as typed and what was expected.
struct usage_error : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// A double in the shortest form that reads back to the same value ("1e-10", not "0.000000").
inline std::string full_precision(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return {buf, r.ptr};
}

/// The values an override may take: an interval, open or closed at each end.
struct range {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  static range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static range open(double lo, double hi) { return {lo, hi, true, true}; }
  [[nodiscard]] bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  [[nodiscard]] std::string str() const {
    if (std::isinf(hi)) return (lo_open ? "> " : ">= ") + full_precision(lo);
    if (std::isinf(lo)) return (hi_open ? "< " : "<= ") + full_precision(hi);
    return std::string("in ") + (lo_open ? "(" : "[") + full_precision(lo) + ", " + full_precision(hi) + (hi_open ? ")" : "]");
  }
};

/// Command line: `--out DIR`, `--json PATH`, `--no-plots`, `--help` and any number of `--set key=value` overrides.
/// Each example applies every key it knows with number() or integer() (which check the value's syntax and range
/// and name the key on error), adds cross-checks with require(), then calls check_all_used(): all before any work.
class cli {
 public:
  std::filesystem::path out_dir = "out";
  std::optional<std::filesystem::path> json_path;
  bool plots = true;

  /// Parses the command line; `--help` prints the options and `keys` (the override keys) and exits 0.
  /// \throws usage_error for an unknown option, a missing value, a `--set` without `=` or a key given twice
  static cli parse(int argc, char** argv, const std::string& name, const std::string& description, const std::string& keys);

  /// Applies the override `key`, if given, to the real-valued `target`: the whole value must be a decimal number
  /// in `allowed` (no trailing characters, no hexadecimal, finite, not subnormal).
  /// \throws usage_error naming the key, the value as typed and what was expected
  void number(const std::string& key, double& target, const range& allowed);

  /// Applies the override `key`, if given, to the integer `target`: the whole value must be a decimal integer
  /// (no decimal point, no exponent) in [lo, hi].
  /// \throws usage_error naming the key, the value as typed and what was expected
  template <class Int>
  void integer(const std::string& key, Int& target, Int lo, Int hi) {
    const auto it = take(key);
    if (!it) return;
    const std::string& text = **it;
    const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    Int v{};
    const auto [end, ec] = std::from_chars(digits(text), text.data() + text.size(), v);
    if (text.empty()) fail(key, text, expected + ", got an empty value");
    if (ec != std::errc{} || end != text.data() + text.size() || v < lo || v > hi) fail(key, text, expected);
    target = v;
    understood_[key] = std::to_string(v);
  }

  /// A check across keys, after every override is applied: `key` (whose current value is `value`) must satisfy
  /// `ok`, described by `expectation` (which names the other keys involved and their values).
  /// \throws usage_error naming the key as typed (or as a default) and the expectation
  void require(bool ok, const std::string& key, double value, const std::string& expectation) const {
    if (ok) return;
    if (const auto it = overrides_.find(key); it != overrides_.end()) fail(key, it->second, expectation);
    throw usage_error(key + " = " + full_precision(value) + " (the default) must be " + expectation);
  }

  /// Every override must have been applied: a typo is an error, not a silent no-op.
  /// \throws usage_error naming the unknown key
  void check_all_used() const {
    for (const auto& [k, v] : overrides_)
      if (!understood_.count(k)) throw usage_error("--set " + k + "=" + v + ": unknown key (--help lists the keys)");
  }

  /// The overrides as typed, "--set a=1 --set b=2" (empty without any).
  [[nodiscard]] std::string given() const {
    std::string s;
    for (const auto& [k, v] : overrides_) s += (s.empty() ? "--set " : " --set ") + k + "=" + v;
    return s;
  }

  /// Prints the overrides as understood, at full precision ("rtol = 1.5e-10"), if any.
  void echo() const {
    if (understood_.empty()) return;
    std::string s;
    for (const auto& [k, v] : understood_) s += (s.empty() ? "" : ", ") + k + " = " + v;
    std::printf("Inputs changed on the command line: %s\n", s.c_str());
  }

  /// Runs `build` (which constructs and validates everything the example will fly) before any work; an
  /// lvtraj::invalid_input it throws becomes a usage_error that names the overrides the user gave.
  template <class Build>
  void validate_model(Build&& build) const {
    try {
      std::forward<Build>(build)();
    } catch (const lvtraj::invalid_input& e) {
      if (overrides_.empty()) throw;
      throw usage_error(given() + " make an invalid model: " + e.what());
    }
  }

 private:
  std::map<std::string, std::string> overrides_;
  std::map<std::string, std::string> understood_;  ///< key -> the value applied, at full precision

  std::optional<const std::string*> take(const std::string& key) {
    const auto it = overrides_.find(key);
    if (it == overrides_.end()) return std::nullopt;
    return &it->second;
  }
  /// Where std::from_chars starts reading: after one leading '+' (which it does not accept itself) before a sign-free
  /// rest, so that "+5" reads as 5 and "+-5", "++5" stay errors.
  static const char* digits(const std::string& text) {
    return text.data() + (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+' ? 1 : 0);
  }
  [[noreturn]] static void fail(const std::string& key, const std::string& text, const std::string& expected) {
    throw usage_error("--set " + key + "=" + text + ": expected " + expected);
  }
};

/// Why a flight did not reach its end ("ground impact at t = 3.1 s, altitude -0.0021 km"); empty if it did.
template <class Flight>
std::string flight_failure(const Flight& f, double planet_radius) {
  if (f.ok()) return {};
  std::ostringstream os;
  os.precision(6);
  os << lvtraj::simulate::to_string(f.status) << " at t = " << f.final_time << " s, altitude "
     << (f.final_inertial.position.norm() - planet_radius) / 1000.0 << " km";
  return os.str();
}

/// The optimiser ended with status evaluation_failed: it has no trajectory, its x is not a result.
template <class Summary>
bool evaluation_failed(const Summary& s) {
  return s.status == decltype(s.status)::evaluation_failed;
}

/// A direct-method optimum and its trajectory flown again with 1 Hz samples (for CSV and figures).
template <class Problem>
struct optimum {
  lvtraj::mission::payload_result<Problem> opt;
  decltype(std::declval<const Problem&>().fly(std::declval<typename Problem::variables>())) flight;
  std::string failure;  ///< empty, or why the optimisation gave no trajectory (status and cause)
  /// The optimisation ended on a trajectory that flies to the end (its payload means something).
  [[nodiscard]] bool usable() const noexcept { return failure.empty(); }
};

template <class Problem>
optimum<Problem> optimise_and_sample(const Problem& p, const typename Problem::variables& x0) {
  auto opt = lvtraj::mission::maximise_payload(p, x0);
  lvtraj::simulate::options dense = p.flight_options();
  dense.sample_interval = 1.0;
  dense.track_path_peaks = true;  // for the summaries' peak q and axial acceleration
  auto flight = p.fly(opt.x, dense);
  std::string failure;
  const auto cause = flight_failure(flight, p.environment().planet.radius());
  if (evaluation_failed(opt.summary))  // opt.failure: the mission layer's diagnosis of the start point
    failure = std::string(to_string(opt.summary.status)) +
              (opt.failure.empty() ? " (the start point flies to its end: a neighbouring difference point did not)"
                                   : ": the flight ends in " + opt.failure);
  else if (!cause.empty())
    failure = std::string(to_string(opt.summary.status)) + ", but the flight at the last point ends in " + cause;
  return {std::move(opt), std::move(flight), std::move(failure)};
}

/// The event table as JSON: time, kind, mass, altitude, inertial position and velocity.
template <int N>
nlohmann::json events_json(std::span<const lvtraj::simulate::event_record<N>> events, double planet_radius) {
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& e : events) {
    arr.push_back({{"t_s", e.t},
                   {"event", lvtraj::vehicle::to_string(e.kind)},
                   {"element", e.element},
                   {"mass_before_kg", e.mass_before},
                   {"mass_after_kg", e.mass_after},
                   {"altitude_km", (e.inertial.position.norm() - planet_radius) / 1000.0},
                   {"inertial_speed_mps", e.inertial.velocity.norm()},
                   {"position_m", {e.inertial.position[0], e.inertial.position[1], e.inertial.position[2]}},
                   {"velocity_mps", {e.inertial.velocity[0], e.inertial.velocity[1], e.inertial.velocity[2]}}});
  }
  return arr;
}

/// One curve of a figure: a CSV file and a legend label.
struct series {
  std::filesystem::path csv;
  std::string label;
  bool has_coast = true;  ///< false: no unpowered arc to draw (and to list in the legend)
};

/// How a figure draws its series.
enum class figure_style {
  paper,    ///< first series powered red / coast blue (the paper's Figs. 5-8); others as thin black overlays
  compare,  ///< one colour per series, powered solid and coast dashed (Fig. 9)
};

/// The executable `name` found in the directories of $PATH, or nullopt.
std::optional<std::filesystem::path> find_program(const std::string& name);

/// Runs `program` with `args` (no shell: each argument reaches it as is), `input` on its standard input.
/// \returns an empty string on exit status 0, else what went wrong ("exit status 1", "killed by signal 9", ...)
std::string run_with_input(const std::filesystem::path& program, const std::vector<std::string>& args,
                           const std::string& input);

/// The gnuplot script of a time profile figure of one CSV column (1-based, of io::trajectory_csv_header). The
/// paths are not in it: the PNG is ARG1 and curve k's CSV is ARG(k+2) (gnuplot -c), so no path is ever parsed
/// as gnuplot syntax.
std::string profile_script(const std::string& title, int column, const std::string& ylabel,
                           const std::vector<series>& curves, figure_style style);

/// An example's output files, all checked before any work and written all-or-nothing: CSV and JSON go to
/// temporary names as they are produced, the figures are drawn from those, and commit() puts every file in place.
/// A run that throws before commit() leaves the previous outputs untouched.
class outputs {
 public:
  /// Checks that the output directory can be created and written, that the JSON path can be written and (with
  /// plots) that gnuplot is installed.
  /// \param args the command line
  /// \param json_name the JSON file's name in the output directory unless `--json` gives a path
  /// \throws lvtraj::io::output_error or usage_error naming the path or the program
  outputs(const cli& args, const std::string& json_name);

  /// Writes `name` in the output directory. \returns where it is until commit() (for plotting)
  std::filesystem::path csv(const std::string& name, std::span<const lvtraj::simulate::sample> samples) {
    return staged_.write(dir_ / name, [&](std::ostream& os) { lvtraj::io::write_trajectory_csv(os, samples); });
  }
  void json(const nlohmann::json& j);
  /// Draws `name` (a PNG in the output directory) with gnuplot.
  /// \throws std::runtime_error naming gnuplot and the file if gnuplot fails
  void plot(const std::string& name, const std::string& title, int column, const std::string& ylabel,
            const std::vector<series>& curves, figure_style style = figure_style::paper) {
    std::vector<std::string> csvs;
    for (const auto& c : curves) csvs.push_back(c.csv.string());
    draw(name, profile_script(title, column, ylabel, curves, style), csvs);
  }
  /// Draws `name` (a PNG in the output directory) with the gnuplot `script`, whose ARG1 is the PNG and ARG2..
  /// are `args` (paths, labels: never parsed as gnuplot syntax).
  /// \throws std::runtime_error naming gnuplot and the file if gnuplot fails
  void draw(const std::string& name, const std::string& script, const std::vector<std::string>& args);
  /// Writes `name` in the output directory through `write(std::ostream&)`. \returns where it is until commit()
  template <class Writer>
  std::filesystem::path file(const std::string& name, Writer&& write) {
    return staged_.write(dir_ / name, std::forward<Writer>(write));
  }
  /// Puts every file in place.
  void commit() { staged_.commit(); }
  [[nodiscard]] const std::filesystem::path& json_path() const noexcept { return json_; }
  /// The figures are drawn (gnuplot was found; not --no-plots).
  [[nodiscard]] bool plotting() const noexcept { return gnuplot_.has_value(); }

 private:
  std::filesystem::path dir_, json_;
  std::optional<std::filesystem::path> gnuplot_;
  lvtraj::io::staged_outputs staged_;
};

/// Prints "value (paper, difference)" cells: value, the paper's value and value - paper, fixed width.
inline std::string cmp(double ours, double paper, int prec = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%9.*f %9.*f %+8.*f", prec, ours, prec, paper, prec, ours - paper);
  return buf;
}

}  // namespace example
