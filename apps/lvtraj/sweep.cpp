// `lvtraj sweep DECK --vary key=a:b:n [--vary key=a:b:n]`: a trade study over one or two deck values. Every point is
// the deck with `--set key=value` for its values, validated before any flight, and solved by the same code path as
// `lvtraj optimise` (solve(), without trajectory files) on its own thread: one deck and one problem per thread,
// each optimisation single-threaded. Writes a table, DECK_sweep.csv, DECK_sweep.json and DECK_sweep.png (payload
// against the parameter; a heat map for two), all-or-nothing.
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <mutex>
#include <ostream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <lvtraj/deck/description.hpp>
#include <lvtraj/deck/reader.hpp>

#include "support/report.hpp"
#include "optimise.hpp"

namespace lvtraj_command {

namespace {

/// The whole of `text` as a finite decimal number, or nullopt.
std::optional<double> whole_number(const std::string& text) {
  const char* first = text.data() + (text.size() > 1 && text[0] == '+' && text[1] != '-' ? 1 : 0);
  const char* last = text.data() + text.size();
  double v = 0.0;
  const auto [end, ec] = std::from_chars(first, last, v);
  if (text.empty() || ec != std::errc{} || end != last || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// The figure: the payload (or final mass, figure_of) against the parameter (points and line), or for two a heat map with the points'
/// values written in it. ARG2 the CSV, ARG3/ARG4 the axis labels (the keys), never parsed as gnuplot syntax.
std::string sweep_script(std::size_t dimensions, const figure_name& figure) {
  const std::string label = figure.label;  // our own text (figure_of), never the user's
  std::string g =
      "set terminal pngcairo size 1000,620 enhanced font 'Sans,12'\nset output ARG1\nset datafile separator ','\n"
      "set grid\nset title 'lvtraj sweep: " + std::string(figure.objective) + "'\nset xlabel ARG3 noenhanced\n";
  if (dimensions == 1)
    return g + "set ylabel '" + label + "'\nset key off\n"
               "plot ARG2 every ::1 using 1:2 with linespoints lw 2.5 pt 7 ps 1.2 lc rgb '#c0392b'\n";
  return g + "set ylabel ARG4 noenhanced\nset cblabel '" + label + "'\nset key off\nset palette rgbformulae 33,13,10\n"
             "plot ARG2 every ::1 using 1:2:3 with image, ARG2 every ::1 using 1:2:(sprintf('%.1f', $3)) with labels "
             "font 'Sans,9'\n";
}

}  // namespace

variation parse_variation(const std::string& text) {
  const auto bad = [&](const std::string& what) { return lvtraj::deck::deck_error(text, "--vary " + text + ": " + what); };
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw bad("must be key=a:b:n (a JSON path or stage2.propellant_kg, first value, last value, number of points)");
  variation v;
  v.key = text.substr(0, eq);
  const std::string range = text.substr(eq + 1);
  const auto c1 = range.find(':'), c2 = c1 == std::string::npos ? c1 : range.find(':', c1 + 1);
  if (c2 == std::string::npos || range.find(':', c2 + 1) != std::string::npos)
    throw bad("the range must be a:b:n (two colons), got \"" + range + "\"");
  const std::string a = range.substr(0, c1), b = range.substr(c1 + 1, c2 - c1 - 1), n = range.substr(c2 + 1);
  const auto first = whole_number(a), last = whole_number(b);
  if (!first) throw bad("the first value a must be a finite decimal number, got \"" + a + "\"");
  if (!last) throw bad("the last value b must be a finite decimal number, got \"" + b + "\"");
  std::size_t count = 0;
  const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), count);
  if (n.empty() || ec != std::errc{} || end != n.data() + n.size() || count < 2 || count > max_points)
    throw bad("the number of points n must be an integer in [2, " + std::to_string(max_points) + "], got \"" + n + "\"");
  if (*first == *last) throw bad("the first and last values are equal (" + a + "): nothing to vary");
  v.first = *first;
  v.last = *last;
  v.count = count;
  return v;
}

int sweep(const std::string& file, const std::vector<std::string>& sets, const std::vector<variation>& vary,
          const output_request& request, int threads) {
  using lvtraj::deck::deck_error;
  if (vary.empty() || vary.size() > 2) throw deck_error("--vary", "--vary: give one or two parameters, got " + std::to_string(vary.size()));
  if (vary.size() == 2 && vary[0].key == vary[1].key) throw deck_error("--vary", "--vary " + vary[0].key + " is given twice");
  for (const auto& v : vary)
    for (const auto& s : sets)
      if (s.substr(0, s.find('=')) == v.key) throw deck_error(v.key, "--vary " + v.key + " and --set " + s + " set the same key");
  const std::size_t n0 = vary[0].count, n1 = vary.size() == 2 ? vary[1].count : 1, n = n0 * n1;
  if (n > max_points) throw deck_error("--vary", "--vary: " + std::to_string(n) + " points, at most " + std::to_string(max_points));
  // every point's deck, loaded and checked before any flight (point k: k / n1 along the first key, k % n1 the second)
  struct point {
    std::vector<double> values;
    lvtraj::deck::description deck;
  };
  std::vector<point> points;
  points.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    point p;
    auto point_sets = sets;
    for (std::size_t i = 0; i < vary.size(); ++i) {
      const auto& v = vary[i];
      const std::size_t j = i == 0 ? k / n1 : k % n1;
      p.values.push_back(v.first + (v.last - v.first) * static_cast<double>(j) / static_cast<double>(v.count - 1));
      point_sets.push_back(v.key + "=" + example::full_precision(p.values.back()));
    }
    try {
      p.deck = lvtraj_command::load(file, point_sets);
      require_supported(p.deck);
    } catch (const deck_error& e) {
      std::string at;
      for (std::size_t i = 0; i < vary.size(); ++i) at += (i ? ", " : "") + vary[i].key + " = " + example::full_precision(p.values[i]);
      throw deck_error(e.path(), std::string(e.what()) + " (at the sweep point " + at + ")");
    }
    points.push_back(std::move(p));
  }
  example::cli where;  // the examples' output checks: the directory and gnuplot, before any work
  where.out_dir = request.dir;
  where.plots = request.plots;
  const std::string stem = std::filesystem::path(file).stem().string();
  example::outputs out(where, stem + "_sweep.json");

  const int workers = std::max(1, std::min(threads, static_cast<int>(n)));
  std::printf("%s: sweep of %zu point(s) over %s%s on %d thread(s)\n", file.c_str(), n, vary[0].key.c_str(),
              vary.size() == 2 ? (" and " + vary[1].key).c_str() : "", workers);
  std::vector<outcome> results(n);
  std::vector<std::string> errors(n);
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex progress;
  const auto t0 = std::chrono::steady_clock::now();
  auto work = [&] {
    for (std::size_t k; (k = next++) < n;) {
      try {
        results[k] = solve(points[k].deck, nullptr, stem, 1);  // the points run in parallel: one thread each
      } catch (const std::exception& e) {  // a point that cannot be solved is a row with its cause, not the end
        errors[k] = e.what();
      }
      const std::size_t d = ++done;
      const std::lock_guard lock(progress);
      std::fprintf(stderr, "\rsweep: %zu/%zu points, %.1f s", d, n,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      std::fflush(stderr);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "\n");

  bool all_converged = true;
  std::string header;
  for (const auto& v : vary) header += v.key + ",";
  const figure_name figure = figure_of(points[0].deck);  // every point has the deck's objective
  header += std::string(figure.key) + ",converged,status,seconds";
  std::printf("\n");
  for (const auto& v : vary) std::printf("%24s ", v.key.c_str());
  std::printf("%14s  %-10s %9s\n", figure.label, "status", "time [s]");
  nlohmann::json js{{"deck", file}, {"overrides", sets}, {"threads", workers}, {"seconds", seconds}};
  for (const auto& v : vary) js["vary"].push_back({{"key", v.key}, {"first", v.first}, {"last", v.last}, {"points", v.count}});
  js["points"] = nlohmann::json::array();
  const auto payload_of = [&](std::size_t k) {
    return results[k].usable && results[k].converged ? results[k].payload : std::numeric_limits<double>::quiet_NaN();
  };
  for (std::size_t k = 0; k < n; ++k) {
    const auto& r = results[k];
    const std::string status = errors[k].empty() ? (r.usable ? r.status : r.status + ", no trajectory") : "error: " + errors[k];
    all_converged = all_converged && errors[k].empty() && r.usable && r.converged;
    for (const double x : points[k].values) std::printf("%24.6g ", x);
    std::printf("%14.2f  %-10s %9.2f\n", payload_of(k), status.c_str(), r.seconds);
    js["points"].push_back({{"values", points[k].values},
                            {figure.key, std::isnan(payload_of(k)) ? nlohmann::json(nullptr) : nlohmann::json(payload_of(k))},
                            {"converged", r.converged && r.usable},
                            {"status", status},
                            {"seconds", r.seconds}});
  }
  const auto csv = out.file(stem + "_sweep.csv", [&](std::ostream& os) {
    os << header << '\n';
    os.precision(10);
    for (std::size_t k = 0; k < n; ++k) {
      for (const double x : points[k].values) os << x << ',';
      const auto& r = results[k];
      os << payload_of(k) << ',' << (r.usable && r.converged ? 1 : 0) << ',' << (errors[k].empty() ? r.status : "error") << ','
         << r.seconds << '\n';
    }
  });
  out.json(js);
  if (out.plotting()) {
    std::vector<std::string> args{csv.string()};
    for (const auto& v : vary) args.push_back(v.key);
    out.draw(stem + "_sweep.png", sweep_script(vary.size(), figure), args);
  }
  out.commit();
  std::printf("\n%zu point(s) in %.2f s on %d thread(s); wrote %s, %s_sweep.csv%s in %s\n", n, seconds, workers,
              out.json_path().c_str(), stem.c_str(), out.plotting() ? (" and " + stem + "_sweep.png").c_str() : "",
              request.dir.c_str());
  if (!all_converged) {
    std::printf("WARNING: at least one point did not converge (payload nan in the table and the CSV).\n");
    return 2;
  }
  return 0;
}

}  // namespace lvtraj_command
