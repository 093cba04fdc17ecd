#pragma once
// `lvtraj optimise DECK`, `lvtraj sweep DECK` and `lvtraj dispersions DECK` (apps/lvtraj/optimise.cpp, hybrid.cpp,
// path.cpp, elliptic.cpp, elements.cpp, inclined.cpp, phased.cpp, sweep.cpp, dispersions.cpp: each problem shape is its own translation unit, ~15-30 s of
// compile; sweep.cpp instantiates none, it calls solve()).
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace lvtraj::deck {
struct description;
}
namespace example {
class outputs;
namespace dispersion_runner {
struct settings;
}
}  // namespace example

namespace lvtraj_command {

/// Where `lvtraj optimise` writes its files: DIR/<stem>_optimise.json, .csv and the _*.png figures.
struct output_request {
  std::filesystem::path dir = "out";
  bool plots = true;
};

/// One optimisation of a deck: what the summary table shows and a sweep collects.
struct outcome {
  double payload = std::numeric_limits<double>::quiet_NaN();  ///< [kg] the optimum payload (hybrid: mode (ii)'s; a fixed
                                                              ///< payload's shape: the final mass)
  bool converged = false;  ///< every optimiser of the method ended at an optimum
  bool usable = false;     ///< the last point flies to its end (its payload means something)
  std::string status;      ///< the optimiser's status (hybrid: mode (ii)'s)
  double seconds = 0.0;    ///< [s] wall time of the optimisation
  std::string table;       ///< the printed summary
  nlohmann::json summary;  ///< the JSON summary
};

/// What a deck's optimisation maximises: its JSON/CSV key, table label and objective, e.g. "payload_kg",
/// "payload [kg]", "maximum payload" (outcome::payload holds its value).
struct figure_name {
  const char* key;
  const char* label;
  const char* objective;
};
figure_name figure_of(const lvtraj::deck::description& d);
/// The deck `file` with the `--set` assignments applied, parsed and checked (deck::load; dispersions.cpp compiles the
/// parser, so no other unit of the command does).
/// \throws lvtraj::deck::deck_error for a bad deck or assignment, naming its JSON path
lvtraj::deck::description load(const std::string& file, const std::vector<std::string>& sets);

/// Refuses a mission outside the supported shapes by its JSON path (before any flight).
/// \throws lvtraj::deck::deck_error naming the path, the value and the supported set
void require_supported(const lvtraj::deck::description& d);

/// Solves a validated deck's mission (require_supported first).
/// \param d the deck
/// \param out where the trajectory CSV and the figures are staged (nullptr: none, as in a sweep)
/// \param stem the output files' name stem
/// \param threads the hybrid method's threads (1 in a sweep, which runs points in parallel)
/// \returns the outcome; its summary is staged into `out` (JSON) only by the caller
outcome solve(const lvtraj::deck::description& d, example::outputs* out, const std::string& stem, int threads);

/// `lvtraj optimise`: loads the deck, solves it, prints the summary table, writes the outputs all-or-nothing.
/// \returns the exit code (0 at the optimum, 2 otherwise: then no file is written)
/// \throws lvtraj::deck::deck_error for a bad deck or a mission shape not supported yet (before any output)
int optimise(const std::string& file, const std::vector<std::string>& sets, const output_request& out);

/// One parameter of a sweep: `key` (a --set path) from `first` to `last` in `count` equal steps.
struct variation {
  std::string key;
  double first = 0.0, last = 0.0;
  std::size_t count = 0;
};

/// The most points a sweep runs (all its decks are held in memory).
inline constexpr std::size_t max_points = 10000;

/// Parses `key=a:b:n` strictly (sweep.cpp): a and b whole finite decimal numbers, a != b, n an integer in [2, max_points].
/// \throws lvtraj::deck::deck_error naming the part, the text as typed and what was expected
variation parse_variation(const std::string& text);

/// `lvtraj sweep`: every point's deck checked before any flight, solved in parallel on `threads` threads (each
/// optimisation single-threaded), a table printed and DECK_sweep.csv, .json, .png written all-or-nothing.
/// \returns the exit code (0 if every point converged, 2 otherwise: the files are written with nan payloads)
/// \throws lvtraj::deck::deck_error for a bad deck, --vary or a point outside the deck's checks
int sweep(const std::string& file, const std::vector<std::string>& sets, const std::vector<variation>& vary,
          const output_request& out, int threads);

/// `lvtraj dispersions` (dispersions.cpp): the Monte Carlo campaign of a hybrid deck with a `dispersions` section,
/// in one process or, started by mpirun, over MPI ranks (argc and argv go to MPI_Init).
/// \returns the exit code (0; 2 if the nominal optimisation does not converge)
/// \throws lvtraj::deck::deck_error for a bad deck or one that cannot be dispersed (before any flight)
int dispersions(const std::string& file, const std::vector<std::string>& sets, const example::dispersion_runner::settings& s,
                int argc, char** argv);

/// The hybrid method, or its polish from the direct optimum (method direct_then_polish), on a validated deck
/// (hybrid.cpp); arguments as for solve().
outcome solve_hybrid(const lvtraj::deck::description& d, example::outputs* out, const std::string& stem, int threads);
/// The direct method with the deck's path constraints (path.cpp); arguments as for solve().
outcome solve_direct_with_path(const lvtraj::deck::description& d, example::outputs* out, const std::string& stem);
/// The direct method to an elliptic orbit injected at perigee (elliptic.cpp); arguments as for solve().
outcome solve_direct_elliptic(const lvtraj::deck::description& d, example::outputs* out, const std::string& stem);
/// A fixed payload to a keplerian target with an angle_table (elements.cpp); arguments as for solve().
outcome solve_elements(const lvtraj::deck::description& d, example::outputs* out, const std::string& stem, int threads);
/// Maximum payload to a circular orbit with the per-phase steering (mission.steering.phases: the polynomial pitch,
/// then the linear tangent; phased.cpp); arguments as for solve().
outcome solve_phased(const lvtraj::deck::description& d, example::outputs* out, const std::string& stem, int threads);
/// Maximum payload to an inclined circular orbit with an inertial_plane_table (inclined.cpp); arguments as for solve().
outcome solve_inclined(const lvtraj::deck::description& d, example::outputs* out, const std::string& stem, int threads);

}  // namespace lvtraj_command
