// The examples' command line, processes and figures compiled once (report.hpp declares them): CLI11 is included only
// here, so no example or unit of the `lvtraj` command compiles it.
#include "report.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

namespace example {

cli cli::parse(int argc, char** argv, const std::string& name, const std::string& description, const std::string& keys) {
  cli c;
  CLI::App app{description, name};
  app.footer(keys);
  std::string out = c.out_dir.string(), json;
  std::vector<std::string> sets;
  // A repeated --out or --json takes the last (scripts/main-job.sh passes `--out out` before the user's options).
  app.add_option("--out", out, "output directory (created if missing)")->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_option("--json", json, "JSON summary path (default DIR/" + name + ".json)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  bool no_plots = false;
  app.add_flag("--no-plots", no_plots, "do not draw the PNG figures (no gnuplot needed)")->disable_flag_override();
  app.add_option("--set", sets, "override an input, key=value (repeatable; keys below)")->allow_extra_args(false);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    std::exit(0);
  } catch (const CLI::ParseError& e) {
    throw usage_error(std::string(e.what()) + " (--help lists the options)");
  }
  if (out.empty()) throw usage_error("--out: expected a directory, got an empty value");
  c.out_dir = out;
  if (app.count("--json")) {
    if (json.empty()) throw usage_error("--json: expected a file path, got an empty value");
    c.json_path = json;
  }
  c.plots = !no_plots;
  for (const auto& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw usage_error("--set " + kv + ": expected key=value");
    const std::string key = kv.substr(0, eq);
    if (!c.overrides_.emplace(key, kv.substr(eq + 1)).second)
      throw usage_error("--set " + key + " is given twice (" + key + "=" + c.overrides_.at(key) + " and " + kv + ")");
  }
  return c;
}

void cli::number(const std::string& key, double& target, const range& allowed) {
  const auto it = take(key);
  if (!it) return;
  const std::string& text = **it;
  const std::string expected = "a number " + allowed.str();
  double v = 0.0;
  const auto [end, ec] = std::from_chars(digits(text), text.data() + text.size(), v);
  if (text.empty()) fail(key, text, expected + ", got an empty value");
  if (ec == std::errc::result_out_of_range) fail(key, text, expected + " (this one is beyond the range of a double)");
  if (ec != std::errc{} || end != text.data() + text.size()) fail(key, text, expected);
  if (!std::isfinite(v)) fail(key, text, "a finite number " + allowed.str());
  if (v != 0.0 && std::abs(v) < std::numeric_limits<double>::min())
    fail(key, text, expected + " (this one is subnormal: below " + full_precision(std::numeric_limits<double>::min()) + ")");
  if (!allowed.contains(v)) fail(key, text, expected);
  target = v;
  understood_[key] = full_precision(v);
}

std::optional<std::filesystem::path> find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const auto candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

std::string run_with_input(const std::filesystem::path& program, const std::vector<std::string>& args,
                                  const std::string& input) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return std::string("pipe: ") + std::strerror(errno);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);  // dup2 clears close-on-exec on stdin
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawn = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawn != 0) {
    ::close(fds[1]);
    return std::string("cannot run it: ") + std::strerror(spawn);
  }
  // A child that exits early must give EPIPE here, not kill this process with SIGPIPE.
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  std::string write_error;
  for (std::size_t done = 0; done < input.size();) {
    const ssize_t n = ::write(fds[1], input.data() + done, input.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      write_error = std::string("writing its script: ") + std::strerror(errno);
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  ::close(fds[1]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ::sigaction(SIGPIPE, &previous, nullptr);
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0) return "exit status " + std::to_string(WEXITSTATUS(status));
  return write_error;
}

std::string profile_script(const std::string& title, int column, const std::string& ylabel,
                                  const std::vector<series>& curves, figure_style style) {
  std::ostringstream g;
  g << "set terminal pngcairo size 1000,620 enhanced font 'Sans,12'\n"
    << "set output ARG1\n"
    << "set datafile separator ','\nset key bottom right box opaque\nset grid\n"
    << "set title '" << title << "'\nset xlabel 'time [s]'\nset ylabel '" << ylabel << "'\n"
    << "plot ";
  const char* colours[] = {"#c0392b", "#2471a3", "#1e8449", "#7d3c98"};
  const int powered = 16;  // the 'powered' column
  std::size_t k = 0;
  auto curve = [&](const char* colour, const char* extra, const std::string& name, int want) {
    g << "ARG" << k + 2 << " every ::1 using 1:($" << powered << "==" << want << "?$" << column << ":NaN) with lines "
      << extra << " lc rgb '" << colour << "' title '" << name << "'";
  };
  for (; k < curves.size(); ++k) {
    if (k) g << ", ";
    if (style == figure_style::paper && k == 0) {
      curve("#c0392b", "lw 2.5", curves[k].label + (curves[k].has_coast ? ": powered" : ""), 1);
      if (curves[k].has_coast) {
        g << ", ";
        curve("#2471a3", "lw 2.5", curves[k].label + ": coast", 0);
      }
    } else if (style == figure_style::paper) {
      curve("#000000", "lw 1 dt 3", curves[k].label + " (overlay)", 1);
      g << ", ";
      curve("#000000", "lw 1 dt 3", "", 0);
    } else if (curves[k].has_coast) {
      curve(colours[k % 4], "lw 2.5", curves[k].label + ": powered", 1);
      g << ", ";
      curve(colours[k % 4], "lw 2.5 dt 2", curves[k].label + ": coast", 0);
    } else {
      curve(colours[k % 4], "lw 2.5", curves[k].label, 1);
    }
  }
  g << "\n";
  return g.str();
}

outputs::outputs(const cli& args, const std::string& json_name)
    : dir_(args.out_dir), json_(args.json_path.value_or(args.out_dir / json_name)) {
  lvtraj::io::require_writable_directory(dir_);
  lvtraj::io::require_writable_file(json_);
  if (args.plots) {
    gnuplot_ = find_program("gnuplot");
    if (!gnuplot_) throw usage_error("gnuplot is not in PATH (Debian: gnuplot-nox); --no-plots skips the figures");
  }
}

void outputs::json(const nlohmann::json& j) {
  staged_.write(json_, [&](std::ostream& os) { os << j.dump(2) << '\n'; });
}

void outputs::draw(const std::string& name, const std::string& script, const std::vector<std::string>& args) {
  if (args.size() > 8) throw std::invalid_argument("plot " + name + ": gnuplot -c passes at most 9 arguments");
  std::vector<std::string> argv{"-c", "/dev/stdin", staged_.stage(dir_ / name).string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const std::string error = run_with_input(gnuplot_.value(), argv, script);
  if (!error.empty()) throw std::runtime_error("gnuplot failed (" + error + ") drawing " + (dir_ / name).string());
}

}  // namespace example
