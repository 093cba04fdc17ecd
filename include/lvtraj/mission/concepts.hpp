#pragma once
/// \file The contracts of a mission problem's parts, one concept per header (mission/problem.hpp composes the
/// parts into one optimisation problem, in the spirit of Ceres' composed cost functors and odeint's policies):
///
///   dynamics::formulation            dynamics/concepts.hpp               the equations of motion flown
///   mission::target                  mission/concepts/target.hpp         what the injection state must satisfy
///   mission::objective(_for)         mission/concepts/objective.hpp      the f minimised
///   mission::start_policy            mission/concepts/start_policy.hpp   where the flight begins
///   mission::control_part(_for)      mission/concepts/control_part.hpp   a slice of x: a vehicle, steering or
///   mission::parameterisation_for                                        launch-delay part; controls<Parts...>
///
/// Each header's comment lists its associated types, valid expressions and laws. A part declares what it is (a
/// control part's kind, a target's or a steering part's traits) and the concept requires the members that follow,
/// so a member missing or misspelt is a compile error, not a feature silently skipped.
#include "lvtraj/dynamics/concepts.hpp"
#include "lvtraj/mission/concepts/control_part.hpp"
#include "lvtraj/mission/concepts/objective.hpp"
#include "lvtraj/mission/concepts/start_policy.hpp"
#include "lvtraj/mission/concepts/target.hpp"
