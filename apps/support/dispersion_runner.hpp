#pragma once
// The Monte Carlo campaign runner shared by examples/dispersions and `lvtraj dispersions` (dispersion_runner.cpp,
// built with Open MPI when CMake finds it): one process by default; under mpirun, rank 0 hands out chunks of sample
// indices to the ranks that ask (dynamic load balancing), computes chunks itself on a second thread and appends
// every finished record to the checkpoint (flushed per chunk). A run that finds a checkpoint of the same campaign
// resumes it: it computes only the samples not in it. Outputs: DIR/STEM.csv (every sample, sorted by index:
// identical for any number of ranks and threads, and after a resume), DIR/STEM.json (the statistics, the reserves
// and the run's timing) and the PNG figures; a progress line on standard error.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <lvtraj/dispersion/campaign.hpp>

namespace CLI {
class App;  // CLI11's application (CLI/CLI.hpp), included by the runner and its callers' .cpp files
}  // namespace CLI

namespace example::dispersion_runner {

/// The command line of a campaign.
struct settings {
  std::uint64_t samples = 1000;
  std::uint64_t seed = 1;
  int threads = 1;
  int chunk = 4;
  std::filesystem::path out = "out/dispersions";
  bool fresh = false;
  std::uint64_t abort_after = 0;
  bool progress = isatty(fileno(stderr)) != 0;
  bool plots = true;
};

/// Parses the command line: `--help` prints the help (exit 0); a bad command line prints "program: what (hint)"
/// on standard error (exit 1). \returns the exit code when the program should stop, nothing to go on
[[nodiscard]] std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const std::string& program,
                                                    const std::string& hint);

/// Adds the campaign's options to `app` (a CLI11 app or subcommand): --samples, --seed, --threads, --chunk, --out
/// (into `out`, checked by finish()), --fresh, --abort-after, --progress/--no-progress, --no-plots (into `no_plots`).
void add_options(CLI::App& app, settings& s, std::string& out, bool& no_plots);
/// Completes `s` after parsing: the output directory and the plots.
/// \throws std::invalid_argument for an empty --out
void finish(settings& s, const std::string& out, bool no_plots);

/// MPI when the process was started by mpirun (Open MPI sets OMPI_COMM_WORLD_SIZE) and the runner was built with
/// MPI; otherwise one process, rank 0 of 1. Finalises MPI when destroyed.
class session {
 public:
  session(int& argc, char**& argv);
  session(const session&) = delete;
  session& operator=(const session&) = delete;
  ~session();
  [[nodiscard]] int rank() const noexcept { return rank_; }
  [[nodiscard]] int ranks() const noexcept { return ranks_; }
  /// Rank 0's `values` to every rank (a no-op for one process).
  void broadcast(std::span<double> values) const;
  /// Runs `body`; an exception under MPI prints "program: what" and aborts every rank (they would wait for rank 0
  /// forever); without MPI it propagates.
  int guard(const std::string& program, const std::function<int()>& body) const;

 private:
  bool mpi_ = false;
  int rank_ = 0, ranks_ = 1;
};

/// A figure drawn from the result file: a histogram of column `y` over the ok samples (bin width `bin`), or with
/// `x` a scatter plot of y against x.
struct figure {
  std::string png, title, y, x;
  double bin = 0.0;
};

/// What the runner needs of a campaign.
struct campaign {
  std::string name;         ///< printed first ("VLS-Alfa dispersions")
  std::string stem;         ///< output files: DIR/STEM.checkpoint, .csv, .json
  std::string fingerprint;  ///< the checkpoint's first line: a checkpoint of another campaign is refused
  std::vector<std::string> columns;
  std::size_t margin_column = 0;
  double payload = 0.0, max_payload = 0.0, nominal_margin = 0.0;  ///< [kg] printed
  std::vector<double> probabilities;                            ///< of the flight performance reserve
  nlohmann::json summary;   ///< the JSON summary's inputs (vehicle, nominal, ...): the runner adds the statistics
  std::vector<figure> figures;
  /// Evaluates `indices` on `threads` threads; `on_record` (may be empty) gets each record as it finishes.
  std::function<std::vector<lvtraj::dispersion::sample_record>(std::span<const std::uint64_t> indices, int threads,
                                                               const std::function<void(const lvtraj::dispersion::sample_record&)>& on_record)>
      evaluate;
};

/// A campaign's evaluate() from an evaluator (dispersion/campaign.hpp): copied, one copy per thread.
template <class Evaluator>
auto evaluate_with(const Evaluator& e) {
  return [e](std::span<const std::uint64_t> indices, int threads,
             const std::function<void(const lvtraj::dispersion::sample_record&)>& on_record) {
    if (!on_record) return lvtraj::dispersion::evaluate(e, indices, threads);
    return lvtraj::dispersion::evaluate(e, indices, threads, [&](const lvtraj::dispersion::sample_record& r) { on_record(r); });
  };
}

/// Runs the campaign on every rank: rank 0 records, prints and writes the outputs, the others compute what it
/// hands them. \returns the exit code (0)
int run(const session& mpi, const settings& s, const campaign& c);

/// The 64-bit FNV-1a hash of `text` (Fowler, Noll & Vo): names a deck's content in a fingerprint.
[[nodiscard]] std::uint64_t fnv1a(const std::string& text);

}  // namespace example::dispersion_runner
