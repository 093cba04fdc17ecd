#pragma once
/// \file The flight's path-peak observer: shows every accepted step to a peak finder (simulate/path.hpp).
///
/// With `options.track_path_peaks` the flight (simulate/fly.hpp) measures the path quantities at every accepted
/// step end and passes them here with the step; it ends a segment at every sub-phase end and chart switch.
/// Otherwise every call is a no-op. Fixed-size scratch (the peak finder's last three step ends): no allocation.
#include <optional>

#include "lvtraj/simulate/path.hpp"
#include "lvtraj/simulate/result.hpp"

namespace lvtraj::simulate::detail {

template <class State>
class path_peak_observer {
 public:
  /// At the flight's start: if `enabled`, the peaks are tracked into `peaks` (emplaced, so present however the
  /// flight ends).
  void start(bool enabled, std::optional<path_peaks>& peaks) {
    if (enabled) out_ = &peaks.emplace();
  }
  [[nodiscard]] bool enabled() const noexcept { return out_ != nullptr; }

  /// After the accepted step `s`, whose end was measured as `p`; `measure(x, t)` measures any state of the step.
  template <class Measure>
  void step_accepted(const step_ends<State>& s, const path_point& p, Measure&& measure) {
    if (out_ != nullptr) finder_.add_step(s.t0, s.x0, s.dx0, s.t1, s.x1, s.dx1, p, measure, *out_);
  }

  /// At the end of a smooth stretch (a segment's end or a chart switch): settles a maximum at its last step end.
  template <class Measure>
  void segment_end(Measure&& measure) {
    if (out_ != nullptr) finder_.close(measure, *out_);
  }

 private:
  peak_finder<State> finder_{};
  path_peaks* out_ = nullptr;  ///< the flight result's peaks; null when not tracked
};

}  // namespace lvtraj::simulate::detail
