// The Monte Carlo campaign runner (dispersion_runner.hpp): one process, or MPI ranks with rank 0 coordinating.
#include "dispersion_runner.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

#include <lvtraj/dispersion/statistics.hpp>

#include "report.hpp"  // find_program, run_with_input (gnuplot without a shell)

#ifdef LVTRAJ_WITH_MPI
#include <mpi.h>
#endif

namespace example::dispersion_runner {

namespace {

namespace disp = lvtraj::dispersion;
using clock_type = std::chrono::steady_clock;

/// A progress line on standard error: samples done, rate, time left.
class progress_line {
 public:
  progress_line(bool on, std::uint64_t total, std::uint64_t done) : on_(on), total_(total), start_done_(done) {}
  void update(std::uint64_t done) {
    const auto now = clock_type::now();
    if (!on_ || (now - last_ < std::chrono::seconds(1) && done < total_)) return;
    last_ = now;
    const double t = std::chrono::duration<double>(now - start_).count();
    const double rate = t > 0 ? static_cast<double>(done - start_done_) / t : 0.0;
    const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\r%llu / %llu samples, %.1f samples/s, %.0f s left   ", static_cast<unsigned long long>(done),
                 static_cast<unsigned long long>(total_), rate, left);
    if (done >= total_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_;
  std::uint64_t total_, start_done_;
  clock_type::time_point start_ = clock_type::now(), last_{};
};

/// Appends to the checkpoint and stops the process hard after `abort_after` new records (the tests' kill).
class recorder {
 public:
  recorder(disp::checkpoint& c, const settings& s, std::uint64_t done) : c_(c), s_(s), p_(s.progress, s.samples, done), done_(done) {}
  void add(std::vector<disp::sample_record> r) {
    c_.append(r);
    fresh_ += r.size();
    done_ += r.size();
    p_.update(done_);
    for (auto& x : r) records_.push_back(std::move(x));
    if (s_.abort_after > 0 && fresh_ >= s_.abort_after) std::_Exit(75);  // as if killed: nothing else is flushed
  }
  std::vector<disp::sample_record>& records() { return records_; }

 private:
  disp::checkpoint& c_;
  const settings& s_;
  progress_line p_;
  std::uint64_t done_, fresh_ = 0;
  std::vector<disp::sample_record> records_;
};

/// Chunks of the pending indices.
std::vector<std::vector<std::uint64_t>> chunks_of(const std::vector<std::uint64_t>& pending, std::size_t size) {
  std::vector<std::vector<std::uint64_t>> out;
  for (std::size_t k = 0; k < pending.size(); k += size)
    out.emplace_back(pending.begin() + static_cast<std::ptrdiff_t>(k),
                     pending.begin() + static_cast<std::ptrdiff_t>(std::min(pending.size(), k + size)));
  return out;
}

/// One process: every pending sample on `threads` threads, each record checkpointed as it finishes.
void run_local(const campaign& c, const std::vector<std::uint64_t>& pending, const settings& s, recorder& rec) {
  (void)c.evaluate(pending, s.threads, [&](const disp::sample_record& r) { rec.add({r}); });
}

#ifdef LVTRAJ_WITH_MPI
constexpr int tag_result = 1, tag_work = 2;

std::vector<double> encode(const std::vector<disp::sample_record>& records) {
  std::vector<double> out;
  for (const auto& r : records) {
    out.push_back(static_cast<double>(r.index));  // exact below 2^53
    out.push_back(static_cast<double>(static_cast<int>(r.status)));
    out.insert(out.end(), r.values.begin(), r.values.end());
  }
  return out;
}
std::vector<disp::sample_record> decode(const std::vector<double>& data, std::size_t columns) {
  std::vector<disp::sample_record> out;
  for (std::size_t k = 0; k + columns + 2 <= data.size(); k += columns + 2) {
    out.push_back({static_cast<std::uint64_t>(data[k]), static_cast<disp::sample_status>(static_cast<int>(data[k + 1])),
                   std::vector<double>(data.begin() + static_cast<std::ptrdiff_t>(k + 2),
                                       data.begin() + static_cast<std::ptrdiff_t>(k + 2 + columns))});
  }
  return out;
}

/// Rank 0: hands out chunks to the ranks that ask (each request carries the asker's last results) and to its own
/// compute thread, records every result; ends when every chunk is recorded and every rank released.
void coordinate(const campaign& c, const std::vector<std::uint64_t>& pending, const settings& s, recorder& rec, int ranks) {
  auto chunks = chunks_of(pending, static_cast<std::size_t>(s.chunk * s.threads));
  std::size_t next = 0, recorded = 0;
  std::mutex m;  // guards next and local_done, shared with the compute thread
  std::vector<std::vector<disp::sample_record>> local_done;
  const auto take = [&]() -> const std::vector<std::uint64_t>* {
    std::lock_guard lock(m);
    return next < chunks.size() ? &chunks[next++] : nullptr;
  };
  std::jthread local([&] {
    while (const auto* chunk = take()) {
      auto r = c.evaluate(*chunk, s.threads, {});
      std::lock_guard lock(m);
      local_done.push_back(std::move(r));
    }
  });
  const std::size_t columns = c.columns.size();
  int active = ranks - 1;
  std::vector<double> buffer;
  while (recorded < chunks.size() || active > 0) {
    bool idle = true;
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, tag_result, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      idle = false;
      int count = 0;
      MPI_Get_count(&st, MPI_DOUBLE, &count);
      buffer.resize(static_cast<std::size_t>(count));
      MPI_Recv(buffer.data(), count, MPI_DOUBLE, st.MPI_SOURCE, tag_result, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (count > 0) {
        rec.add(decode(buffer, columns));
        ++recorded;
      }
      const auto* chunk = take();
      if (chunk) {
        MPI_Send(chunk->data(), static_cast<int>(chunk->size()), MPI_UINT64_T, st.MPI_SOURCE, tag_work, MPI_COMM_WORLD);
      } else {
        MPI_Send(nullptr, 0, MPI_UINT64_T, st.MPI_SOURCE, tag_work, MPI_COMM_WORLD);  // released
        --active;
      }
    }
    std::vector<std::vector<disp::sample_record>> mine;
    {
      std::lock_guard lock(m);
      mine.swap(local_done);
    }
    for (auto& r : mine) {
      idle = false;
      rec.add(std::move(r));
      ++recorded;
    }
    if (idle) std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
}

/// Ranks > 0: ask (with the last chunk's results), compute, until released.
void work(const campaign& c, const settings& s) {
  std::vector<double> results;
  std::vector<std::uint64_t> chunk;
  for (;;) {
    MPI_Send(results.data(), static_cast<int>(results.size()), MPI_DOUBLE, 0, tag_result, MPI_COMM_WORLD);
    MPI_Status st;
    MPI_Probe(0, tag_work, MPI_COMM_WORLD, &st);
    int count = 0;
    MPI_Get_count(&st, MPI_UINT64_T, &count);
    chunk.resize(static_cast<std::size_t>(count));
    MPI_Recv(chunk.data(), count, MPI_UINT64_T, 0, tag_work, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (count == 0) return;
    results = encode(c.evaluate(chunk, s.threads, {}));
  }
}
#endif

/// A figure drawn by gnuplot from the result file (ARG1 the PNG, ARG2 the CSV: no path in the script).
void plot(const std::filesystem::path& gnuplot, const std::filesystem::path& csv, const std::filesystem::path& png,
          const figure& f, const std::vector<std::string>& columns) {
  const auto column = [&](const std::string& name) {  // 1-based, after index and status
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw std::invalid_argument("plot: no column " + name);
    return std::to_string(3 + (it - columns.begin()));
  };
  std::ostringstream g;
  g << "set terminal pngcairo size 900,600 noenhanced font 'Sans,12'\nset output ARG1\nset datafile separator ','\n"
    << "set grid\nset key off\nset title '" << f.title << "'\n";
  const std::string ok = "(strcol(2) eq 'ok' ? $" + column(f.y) + " : NaN)";
  if (f.x.empty()) {
    g << "set xlabel '" << f.y << "'\nset ylabel 'samples'\nset style fill solid 0.6\nw = " << f.bin << "\n"
      // Each ok sample counts 1 in its bin (a NaN x would split the frequency sums into separate blocks).
      << "plot ARG2 every ::1 using (w * floor($" << column(f.y) << " / w) + w / 2):(strcol(2) eq 'ok' ? 1.0 : 0.0) smooth frequency"
      << " with boxes lc rgb '#2471a3'\n";
  } else {
    g << "set xlabel '" << f.x << "'\nset ylabel '" << f.y << "'\n"
      << "plot ARG2 every ::1 using " << column(f.x) << ":" << ok << " with points pt 7 ps 0.3 lc rgb '#c0392b'\n";
  }
  const std::string error = run_with_input(gnuplot, {"-c", "/dev/stdin", png.string(), csv.string()}, g.str());
  if (!error.empty()) throw std::runtime_error("gnuplot failed (" + error + ") drawing " + png.string());
}

nlohmann::json summary_json(const disp::campaign_statistics& st, const settings& s, const campaign& c) {
  nlohmann::json j = c.summary;
  j["inputs"]["samples"] = s.samples;
  j["inputs"]["seed"] = s.seed;
  j["failure_rate"] = st.failure_rate;
  for (int k = 0; k < disp::sample_status_count; ++k)
    j["status"][disp::to_string(static_cast<disp::sample_status>(k))] = st.by_status[static_cast<std::size_t>(k)];
  const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  for (const auto& r : st.reserves)
    j["flight_performance_reserve"].push_back({{"probability", r.probability}, {"margin_quantile_kg", num(r.margin_quantile)},
                                               {"reserve_kg", num(r.reserve)}, {"covered", r.covered()}});
  for (const auto& col : st.columns) {
    nlohmann::json p;
    for (std::size_t k = 0; k < st.percentile_levels.size(); ++k) {
      char key[32];
      std::snprintf(key, sizeof key, "%g", 100.0 * st.percentile_levels[k]);  // "0.135", "50", "99.865"
      p[key] = num(col.percentiles[k]);
    }
    j["outputs"][col.name] = {{"count", col.count}, {"mean", col.mean}, {"sd", col.standard_deviation}, {"min", col.min},
                              {"max", col.max}, {"percentiles", p}};
  }
  return j;
}

}  // namespace

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, const std::string& program, const std::string& hint) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << program << ": " << e.what() << " (" << hint << ")\n";
    return 1;
  }
  return std::nullopt;
}

void add_options(CLI::App& app, settings& s, std::string& out, bool& no_plots) {
  out = s.out.string();
  app.add_option("--samples", s.samples, "number of samples")->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
  // CLI11 reads "-1" (and 2^64) into an unsigned integer as 2^64 - 1: only decimal digits that fit are a count or a seed.
  const CLI::Validator digits(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || ec != std::errc{} || end != text.data() + text.size())
          return "expected a whole number in [0, 18446744073709551615], got \"" + text + "\"";
        return {};
      },
      "UINT");
  app.add_option("--seed", s.seed, "the campaign's seed (sample i's draws depend only on seed and i)")->check(digits);
  app.add_option("--threads", s.threads, "threads per process")->check(CLI::Range(1, 256));
  app.add_option("--chunk", s.chunk, "MPI: samples per thread in a chunk handed out")->check(CLI::Range(1, 100000));
  app.add_option("--out", out, "output directory (created if missing)")->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_flag("--fresh", s.fresh, "ignore an existing checkpoint");
  app.add_option("--abort-after", s.abort_after, "stop hard after this many new records (tests the resume)")->check(digits);
  app.add_flag("--progress,!--no-progress", s.progress, "progress line on standard error");
  app.add_flag("--no-plots", no_plots, "do not draw the PNG figures (no gnuplot needed)")->disable_flag_override();
}

void finish(settings& s, const std::string& out, bool no_plots) {
  if (out.empty()) throw std::invalid_argument("--out: expected a directory, got an empty value");
  s.out = out;
  s.plots = !no_plots;
  if (s.plots && !find_program("gnuplot"))
    throw std::runtime_error("gnuplot is not in PATH (Debian: gnuplot-nox); --no-plots skips the figures");
}

session::session([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef LVTRAJ_WITH_MPI
  // Under mpirun (Open MPI sets OMPI_COMM_WORLD_SIZE); a plain start never initialises MPI.
  mpi_ = std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr;
  if (mpi_) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);  // only the main thread calls MPI
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
  }
#endif
}

session::~session() {
#ifdef LVTRAJ_WITH_MPI
  if (mpi_) MPI_Finalize();
#endif
}

void session::broadcast([[maybe_unused]] std::span<double> values) const {
#ifdef LVTRAJ_WITH_MPI
  if (mpi_) MPI_Bcast(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
#endif
}

int session::guard([[maybe_unused]] const std::string& program, const std::function<int()>& body) const {
  if (!mpi_) return body();
#ifdef LVTRAJ_WITH_MPI
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);  // the other ranks would wait for rank 0 forever
  }
#endif
  return 1;
}

int run(const session& mpi, const settings& s, const campaign& c) {
  if (mpi.rank() != 0) {
#ifdef LVTRAJ_WITH_MPI
    work(c, s);
#endif
    return 0;
  }
  const int ranks = mpi.ranks();
  std::filesystem::create_directories(s.out);
  disp::checkpoint cp((s.out / (c.stem + ".checkpoint")).string(), c.fingerprint, c.columns, s.fresh);
  const auto todo = disp::pending(s.samples, cp.resumed());
  std::printf("%s: %llu samples (%zu resumed), seed %llu, %d rank(s) x %d thread(s); nominal payload %.3f kg "
              "(maximum %.3f kg), margin %.3f kg\n",
              c.name.c_str(), static_cast<unsigned long long>(s.samples), cp.resumed().size(), static_cast<unsigned long long>(s.seed),
              ranks, s.threads, c.payload, c.max_payload, c.nominal_margin);
  std::fflush(stdout);
  recorder rec(cp, s, s.samples - todo.size());
  const auto t1 = clock_type::now();
#ifdef LVTRAJ_WITH_MPI
  if (ranks > 1) coordinate(c, todo, s, rec, ranks);
  else run_local(c, todo, s, rec);
#else
  run_local(c, todo, s, rec);
#endif
  const double compute_s = std::chrono::duration<double>(clock_type::now() - t1).count();
  auto all = cp.resumed();
  for (auto& r : rec.records()) all.push_back(std::move(r));
  disp::sort_and_check(all, s.samples);
  const auto csv = s.out / (c.stem + ".csv");
  disp::write_records(csv.string(), c.columns, all);
  const std::vector<double> percentiles{0.00135, 0.01, 0.05, 0.5, 0.95, 0.99, 0.99865};
  const auto st = disp::summarise(all, c.columns, c.margin_column, c.nominal_margin, c.probabilities, percentiles);
  auto j = summary_json(st, s, c);
  const double computed = static_cast<double>(todo.size());
  const double per_core = compute_s > 0 ? computed / compute_s / (ranks * s.threads) : 0.0;
  j["run"] = {{"ranks", ranks}, {"threads", s.threads}, {"computed_samples", todo.size()}, {"campaign_s", compute_s},
              {"samples_per_s", compute_s > 0 ? computed / compute_s : 0.0}, {"samples_per_s_per_core", per_core}};
  if (c.summary.contains("run")) j["run"].update(c.summary.at("run"));  // the caller's timings (the nominal's)
  std::ofstream((s.out / (c.stem + ".json")).string()) << j.dump(2) << "\n";
  const auto& m = st.columns[c.margin_column];
  std::printf("margin: mean %.3f kg, sd %.3f kg, min %.3f kg; failures %.4f %%\n", m.mean, m.standard_deviation, m.min,
              100.0 * st.failure_rate);
  for (const auto& r : st.reserves) {
    if (r.covered()) std::printf("flight performance reserve at %.2f %%: %.3f kg\n", 100.0 * r.probability, r.reserve);
    else std::printf("flight performance reserve at %.2f %%: not covered (failures above %.2f %%)\n", 100.0 * r.probability,
                     100.0 * (1.0 - r.probability));
  }
  if (s.plots) {
    const auto gnuplot = find_program("gnuplot");
    if (!gnuplot) throw std::runtime_error("gnuplot is not in PATH (Debian: gnuplot-nox); --no-plots skips the figures");
    for (const auto& f : c.figures) plot(*gnuplot, csv, s.out / f.png, f, c.columns);
  }
  std::printf("%zu samples in %.2f s (%.2f samples/s per core); wrote %s/%s.{csv,json}%s\n", todo.size(), compute_s, per_core,
              s.out.c_str(), c.stem.c_str(), s.plots ? (" and " + std::to_string(c.figures.size()) + " PNG figures").c_str() : "");
  return 0;
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV offset basis
  for (const unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;  // FNV prime
  }
  return h;
}

}  // namespace example::dispersion_runner
