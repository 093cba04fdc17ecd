#pragma once
// A deck's per-phase steering (mission.steering.phases) as one mission steering part: the paper's polynomial pitch
// (Eq. 24, knot at the first burnout) from lift-off, then the in-plane linear tangent (Bryson & Ho 1975, sec. 2.7)
// from a named stage's ignition to injection (mission::phased_program), for `lvtraj optimise` (phased.cpp) and
// `lvtraj fly` (main.cpp, at the deck's start values).
#include <array>
#include <optional>
#include <span>

#include <lvtraj/control/linear_tangent.hpp>
#include <lvtraj/deck/build.hpp>
#include <lvtraj/mission/controls.hpp>

namespace lvtraj_command {

/// The linear tangent from its own layout [pitch0_deg, tan_pitch_rate_per_s, yaw0_deg, yaw_rate_deg_per_s]
/// (mission::law_program's Make).
using linear_tangent_maker = lvtraj::control::linear_tangent (*)(std::span<const double>);
using linear_tangent_program = lvtraj::mission::law_program<lvtraj::control::linear_tangent, linear_tangent_maker>;
using phased_steering = lvtraj::mission::phased_program<lvtraj::mission::polynomial_pitch_program, linear_tangent_program>;

/// The deck's steering part: its bounds, the linear tangent from the named stage's ignition (deck::linear_tangent_phase_of),
/// the pitch's t_bf at that ignition (or, with last_knot "final_burnout", at the final burnout).
/// \throws deck::deck_error for a vertical rise not before the first burnout or a stage that leaves the pitch one sub-phase
inline phased_steering phased_steering_of(const lvtraj::deck::description& d, const lvtraj::deck::deck_vehicle& v) {
  const auto& s = d.mission.steering;
  (void)lvtraj::deck::polynomial_pitch_of(s, v);  // the check of the vertical rise against t_b1
  const lvtraj::mission::polynomial_pitch_program pitch{s.vertical_rise,
                                                        lvtraj::mission::pitch_knot::first_burnout,
                                                        {s.beta.min[0], s.beta.min[1], s.beta.min[2]},
                                                        {s.beta.max[0], s.beta.max[1], s.beta.max[2]}};
  // In-plane: the yaw and its rate held at 0 (bounds min = max: the optimiser does not move them). Typical moves:
  // 10 deg of pitch0 (a table node's) and 1e-3 /s of c (over VLS-1's 75 s last burn, 0.075 of tan(pitch), ~4 deg).
  const linear_tangent_program tangent{&lvtraj::control::linear_tangent::from_parameters,
                                       {s.pitch0.min, s.tan_pitch_rate.min, 0.0, 0.0},
                                       {s.pitch0.max, s.tan_pitch_rate.max, 0.0, 0.0},
                                       {10.0, 1e-3, 1.0, 1.0}};
  phased_steering p{pitch, tangent, lvtraj::deck::linear_tangent_phase_of(s, v)};
  // last_knot "final_burnout": the paper's t_bf, at the end of the flight (the hybrid method's lower flight), instead
  if (s.last_knot == "final_burnout") p.first.phases = lvtraj::mission::polynomial_pitch_program::every_phase;
  return p;
}

/// The deck's start values in the part's layout: beta1..3 [rad], pitch0 [deg], c [1/s], yaw0 and its rate (0).
inline std::array<double, phased_steering::size> phased_start(const lvtraj::deck::description& d) {
  const auto& s = d.mission.steering;
  return {s.beta.start[0], s.beta.start[1], s.beta.start[2], s.pitch0.start, s.tan_pitch_rate.start, 0.0, 0.0};
}

}  // namespace lvtraj_command
