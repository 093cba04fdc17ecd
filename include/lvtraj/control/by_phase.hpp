#pragma once
/// \file Chaining steering laws across phases: `by_phase<LawA, LawB, ...>` flies law j from the
/// sub-phase `first[j]` (the running sub-phase index of steering_context::phase, as simulate::initial_condition
/// counts them) up to the sub-phase before `first[j + 1]`, so any family flies any phase. first[0] must be 0 and the
/// firsts strictly increasing.
///
/// Extra states: each law's own, one after the other (law j's at offset_of(j)), then one of by_phase's own: the
/// start time of the current segment (a constant between segment starts, rate 0), so that each law sees
/// steering_context::phase_start as the start of ITS segment (a linear tangent law spanning a booster phase and the
/// core phase after it keeps one clock). When a segment starts (simulator hook on_phase_start, at
/// ctx.phase == first[j]) its law's extra states are initialised from the state there (control::start_extra: the
/// primer law's direction and rate, or initial_extra()); the laws of other segments keep theirs (rate 0). A flight
/// resumed inside a segment starts that segment's law and clock at the resume point (initial_extra_at).
///
/// Breakpoints are every law's (times since lift-off; a kink of a law outside its segment only ends a step).
#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "lvtraj/control/steering.hpp"
#include "lvtraj/core/error.hpp"
#include "lvtraj/core/scalar.hpp"

namespace lvtraj::control {

template <steering_law... Laws>
struct by_phase {
  static_assert(sizeof...(Laws) >= 1);
  static constexpr std::size_t count = sizeof...(Laws);
  static constexpr std::array<int, count> sub_states{Laws::extra_states...};
  /// Offset of law j's extra states.
  static constexpr int offset_of(std::size_t j) {
    int o = 0;
    for (std::size_t i = 0; i < j; ++i) o += sub_states[i];
    return o;
  }
  static constexpr int clock = offset_of(count);  ///< index of the segment start time
  static constexpr int extra_states = clock + 1;
  static constexpr bool needs_inertial_state = (control::needs_inertial_state<Laws> || ...);
  /// Its laws' states and its clock start from the state where each segment starts; it has every law's
  /// breakpoints (none, possibly) and reads the inertial vectors where the active law does.
  static constexpr law_traits traits{.start = extra_start::from_state,
                                     .inertial = needs_inertial_state ? inertial_vectors::per_phase : inertial_vectors::never,
                                     .breakpoints = true,
                                     .phase_hook = true};

  std::tuple<Laws...> laws;
  std::array<std::size_t, count> first{};  ///< first sub-phase of each law's segment

  void validate() const {
    if (first[0] != 0) throw invalid_input("by_phase.first[0]", static_cast<double>(first[0]), "0");
    for (std::size_t j = 1; j < count; ++j)
      if (!(first[j] > first[j - 1]))
        throw invalid_input(label("by_phase").at("first", static_cast<int>(j)).str(), static_cast<double>(first[j]),
                            "strictly increasing");
    each([](const auto& law, auto) { law.validate(); });
  }

  /// Whether the law flying sub-phase `phase` reads the inertial vectors (the others do not pay for them).
  [[nodiscard]] bool needs_inertial_state_in(std::size_t phase) const noexcept {
    bool needed = false;
    with(segment_of(phase), [&](const auto& law, auto) { needed = control::needs_inertial_state_in(law, phase); });
    return needed;
  }

  /// The segment flying sub-phase `phase`: the last j with first[j] <= phase.
  [[nodiscard]] std::size_t segment_of(std::size_t phase) const noexcept {
    std::size_t j = 0;
    while (j + 1 < count && first[j + 1] <= phase) ++j;
    return j;
  }

  [[nodiscard]] std::array<double, extra_states> initial_extra_at(const steering_context<double>& c) const {
    std::array<double, extra_states> e{};
    const std::size_t active = segment_of(c.phase);
    each([&](const auto& law, auto offset) {
      using L = std::decay_t<decltype(law)>;
      if constexpr (L::extra_states > 0) {
        std::array<double, L::extra_states> mine{};  // a law that starts only from a state: zero until its segment
        if constexpr (L::traits.start == extra_start::fixed) mine = law.initial_extra();
        for (int k = 0; k < L::extra_states; ++k) e[offset + k] = mine[k];
      }
    });
    start_segment(active, c, e.data());
    return e;
  }

  /// Simulator hook: starts law j's segment at its first sub-phase, and forwards the hook to the active law.
  void on_phase_start(const steering_context<double>& c, double* extra) const {
    const std::size_t j = segment_of(c.phase);
    if (c.phase == first[j]) start_segment(j, c, extra);
    with(j, [&](const auto& law, auto offset) {
      if constexpr (std::decay_t<decltype(law)>::traits.phase_hook) law.on_phase_start(segment_context(c, extra), extra + offset);
    });
  }

  template <class Scalar>
  [[nodiscard]] dynamics::thrust_angles<Scalar> angles(const steering_context<Scalar>& c, const Scalar* extra) const {
    dynamics::thrust_angles<Scalar> out{};
    with(segment_of(c.phase), [&](const auto& law, auto offset) { out = law.angles(segment_context(c, extra), extra + offset); });
    return out;
  }
  template <class Scalar>
  void derivative(const steering_context<Scalar>& c, const Scalar* extra, Scalar* dextra) const {
    for (int k = 0; k < extra_states; ++k) dextra[k] = Scalar(0);  // inactive laws and the clock are frozen
    with(segment_of(c.phase), [&](const auto& law, auto offset) {
      if constexpr (std::decay_t<decltype(law)>::extra_states > 0)
        law.derivative(segment_context(c, extra), extra + offset, dextra + offset);
    });
  }

  [[nodiscard]] std::array<double, (breakpoint_count<Laws> + ... + 0)> breakpoints() const {
    std::array<double, (breakpoint_count<Laws> + ... + 0)> b{};
    std::size_t n = 0;
    each([&](const auto& law, auto) {
      if constexpr (std::decay_t<decltype(law)>::traits.breakpoints)
        for (const double t : law.breakpoints()) b[n++] = t;
    });
    return b;
  }

 private:
  /// Calls f(law_j, offset_j) for every law, offset_j as a std::integral_constant.
  template <class F>
  void each(F&& f) const {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (f(std::get<I>(laws), std::integral_constant<int, offset_of(I)>{}), ...);
    }(std::index_sequence_for<Laws...>{});
  }
  /// Calls f(law_j, offset_j) for law j only (a run-time index onto the compile-time list: no virtual call).
  template <class F>
  void with(std::size_t j, F&& f) const {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      (void)((j == I ? (f(std::get<I>(laws), std::integral_constant<int, offset_of(I)>{}), true) : false) || ...);
    }(std::index_sequence_for<Laws...>{});
  }
  void start_segment(std::size_t j, const steering_context<double>& c, double* extra) const {
    extra[clock] = c.t;
    with(j, [&](const auto& law, auto offset) {
      using L = std::decay_t<decltype(law)>;
      if constexpr (L::extra_states > 0) {
        const auto e = start_extra(law, segment_context(c, extra));
        for (int k = 0; k < L::extra_states; ++k) extra[offset + k] = e[k];
      }
    });
  }
  /// The context a law sees: its phase starts where its segment started.
  template <class Scalar>
  [[nodiscard]] static steering_context<Scalar> segment_context(const steering_context<Scalar>& c, const Scalar* extra) {
    steering_context<Scalar> s;
    s.t = c.t;
    s.r = c.r;
    s.u = c.u;
    s.v = c.v;
    s.altitude = c.altitude;
    s.mu = c.mu;
    s.burning = c.burning;
    s.phase = c.phase;
    s.phase_start = value(extra[clock]);
    if constexpr (needs_inertial_state) {  // otherwise they were never formed (zero where not needed)
      s.position = c.position;
      s.velocity = c.velocity;
      s.up = c.up;
      s.e_theta = c.e_theta;
      s.e_h = c.e_h;
    }
    return s;
  }
};

/// by_phase from the laws and the first sub-phase of each: make_by_phase({0, 3}, table, primer).
template <steering_law... Laws>
[[nodiscard]] by_phase<Laws...> make_by_phase(const std::array<std::size_t, sizeof...(Laws)>& first, const Laws&... laws) {
  return {{laws...}, first};
}

}  // namespace lvtraj::control
