#pragma once
/// \file Flight elements: the compile-time building blocks of a vehicle's sequence.
///
/// Every element type E provides
///   - `E::max_phases` : the most sub-phases it can emit (a compile-time constant, so the event table is a
///     fixed-size array);
///   - `e.mass()` : what it weighs at lift-off [kg];
///   - `e.validate(who)` : throws lvtraj::invalid_input on a meaningless parameter;
///   - `e.for_each_phase(emit)` : calls `emit(phase<Aero>)` once per sub-phase, in flight order. A sub-phase is a
///     time interval with constant thrust parameters; its end is an exact event (ignition, burnout, jettison, coast
///     end) at which `drop_mass` is jettisoned. The simulator integrates each sub-phase without straddling its end.
#include <algorithm>
#include <limits>
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <boost/hana.hpp>

#include "lvtraj/vehicle/stage.hpp"

namespace lvtraj::vehicle {

namespace hana = boost::hana;

/// What ends a sub-phase.
enum class event_kind { liftoff, resume, ignition, burnout, cutoff, coast_end, fairing_jettison, injection, ground_impact };

[[nodiscard]] constexpr const char* to_string(event_kind k) noexcept {
  switch (k) {
    case event_kind::liftoff: return "lift-off";
    case event_kind::resume: return "resume";
    case event_kind::ignition: return "ignition";
    case event_kind::burnout: return "burnout";
    case event_kind::cutoff: return "cutoff";
    case event_kind::coast_end: return "coast end";
    case event_kind::fairing_jettison: return "fairing jettison";
    case event_kind::injection: return "injection";
    case event_kind::ground_impact: return "ground impact";
  }
  return "?";
}

/// The summed propulsion of the engines burning in a sub-phase: F(p) = F_vac - p A_e (clamped at 0), mdot.
struct thrust_state {
  double vacuum_thrust = 0.0;  ///< [N]
  double exit_area = 0.0;      ///< [m^2]
  double mass_flow = 0.0;      ///< [kg/s]

  template <class Kind>
  void add(const propulsion::engine<Kind>& e) noexcept {
    vacuum_thrust += e.vacuum_thrust();
    exit_area += e.exit_area;
    mass_flow += e.mass_flow;
  }
  template <class Scalar>
  [[nodiscard]] Scalar thrust(const Scalar& p) const {
    const Scalar f = vacuum_thrust - p * exit_area;
    return value(f) > 0.0 ? f : Scalar(0.0);
  }
  [[nodiscard]] bool burning() const noexcept { return mass_flow > 0.0; }
};

namespace detail {
/// A cut-off time must lie in (0, t_depletion]: beyond depletion there is no propellant to burn.
inline void check_cutoff(const label& who, double t, double depletion) {
  check::finite(who, t);
  if (!(t > 0.0 && t <= depletion))
    throw invalid_input(who.str(), t, "> 0 and <= the stage's burn time to depletion, " + std::to_string(depletion) + " s");
}
}  // namespace detail

/// One sub-phase: its duration, propulsion, the configuration's aerodynamics and what happens at its end.
template <class Aero>
struct phase {
  double duration;
  thrust_state propulsion;
  const Aero* aero;
  double drop_mass;   ///< [kg] jettisoned at the end of the sub-phase
  event_kind end;
  int member;         ///< which stage of the element the end event concerns (0 for single-stage elements)
};

/// A serial stage: ignites when the previous element ends, burns to depletion (or to its engine cut-off), then its
/// dry mass (and any unburnt propellant) is jettisoned.
template <class Stage>
struct burn {
  using stage_type = Stage;
  static constexpr std::size_t max_phases = 1;
  Stage stage;
  /// [s] engine cut-off this long after ignition (guidance shutdown: the fixed-payload objective's free final burn
  /// time); 0: burn to depletion. The unburnt propellant stays in the stage as propellant (the margin) and is
  /// jettisoned with it; the dry mass stays what the stage says. Set it with set_final_burn_time().
  double cutoff = 0.0;

  [[nodiscard]] double mass() const noexcept { return stage.mass(); }
  /// [s] how long the engine burns: to cut-off, or to depletion.
  [[nodiscard]] double burn_duration() const noexcept { return cutoff > 0.0 ? cutoff : stage.burn_time(); }
  /// [kg] propellant left in the stage at cut-off (0 when burnt to depletion).
  [[nodiscard]] double unburnt_propellant() const noexcept {
    return cutoff > 0.0 ? stage.propellant_mass() - stage.engine.mass_flow * cutoff : 0.0;
  }
  void validate(const label& who) const {
    stage.validate(who);
    if (cutoff != 0.0) detail::check_cutoff(who / "final_burn_time", cutoff, stage.burn_time());
  }
  template <class Emit>
  void for_each_phase(Emit&& emit) const {
    thrust_state th;
    th.add(stage.engine);
    emit(phase<typename Stage::aero_type>{burn_duration(), th, &stage.aero, stage.dry_mass() + unburnt_propellant(),
                                          cutoff > 0.0 ? event_kind::cutoff : event_kind::burnout, 0});
  }
};

/// An unpowered arc of given duration. Its drag area is its own (default 0: above the sensible atmosphere).
struct coast {
  static constexpr std::size_t max_phases = 1;
  double duration = 0.0;                ///< [s]; a decision variable of the direct method
  aero::constant_drag_area aero{};

  [[nodiscard]] double mass() const noexcept { return 0.0; }
  void validate(const label& who) const {
    check::non_negative(who / "duration", duration);
    aero.validate(who);
  }
  template <class Emit>
  void for_each_phase(Emit&& emit) const {
    // emitted even when 0 s long, so that sub-phase indices do not depend on the coast's value
    emit(phase<aero::constant_drag_area>{duration, {}, &aero, 0.0, event_kind::coast_end, 0});
  }
};

namespace detail {
/// A member of a group of stages burning side by side (parallel<>, a sequence's core with its booster groups).
template <class Aero>
struct group_member {
  double ignition = 0.0, burnout = 0.0;  ///< [s] after the group's start
  double dry = 0.0;                      ///< [kg] dropped at its burnout
  const Aero* aero = nullptr;            ///< the configuration's aerodynamics while it is the first to go
  thrust_state engine{};
  int id = 0;                            ///< the phase's `member` when its end concerns this member
};

/// Emits the sub-phases of the first `used` members of a group: boundaries at every ignition and burnout, in time
/// order, simultaneous events merged into one boundary. In each, the thrust is that of the members lit and still
/// attached (summed in member order), the aero that of the attached member that burns out first, and the drop the
/// dry masses of the members burning out at its end.
template <class Aero, std::size_t N, class Emit>
void emit_group_phases(const std::array<group_member<Aero>, N>& m, std::size_t used, Emit&& emit) {
  // The unused slots sort last (+inf), so the whole array is sorted: a fixed-length sort, which GCC 12 does not
  // misread as out of bounds (-Warray-bounds), as it did a sort of the first 2 used.
  std::array<double, 2 * N> times;
  times.fill(std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < used; ++i) {
    times[2 * i] = m[i].ignition;
    times[2 * i + 1] = m[i].burnout;
  }
  std::sort(times.begin(), times.end());
  double t0 = 0.0;
  for (std::size_t j = 0; j < 2 * used; ++j) {
    const double t1 = times[j];
    if (!(t1 > t0)) continue;
    thrust_state th;
    const Aero* aero = nullptr;
    double first_burnout = 0.0;
    double drop = 0.0;
    int who = -1;
    event_kind end = event_kind::ignition;
    for (std::size_t i = 0; i < used; ++i) {
      const bool attached = m[i].burnout > t0;  // not yet jettisoned during (t0, t1)
      if (!attached) continue;
      if (m[i].ignition <= t0) {
        th.vacuum_thrust += m[i].engine.vacuum_thrust;
        th.exit_area += m[i].engine.exit_area;
        th.mass_flow += m[i].engine.mass_flow;
      }
      if (aero == nullptr || m[i].burnout < first_burnout) {
        aero = m[i].aero;
        first_burnout = m[i].burnout;
      }
      if (m[i].burnout == t1) {
        drop += m[i].dry;
        end = event_kind::burnout;
        if (who < 0) who = m[i].id;
      }
      if (m[i].ignition == t1 && who < 0) who = m[i].id;
    }
    emit(phase<Aero>{t1 - t0, th, aero, drop, end, who < 0 ? m[0].id : who});
    t0 = t1;
  }
}
}  // namespace detail

/// Stages burning together, each with its own ignition delay (0: at the element's start; > 0: air-lit) and its
/// own burn time, each jettisoned at its own burnout (Ariane 5's solids beside the cryogenic core). The element
/// ends when its last member burns out. The configuration's drag area is that of the attached member that burns
/// out first (the outermost one: the boosters while they are attached). All members share one aero type.
template <class... Stages>
struct parallel {
  static constexpr std::size_t size = sizeof...(Stages);
  static_assert(size >= 2, "a parallel group needs at least two stages");
  using aero_type = typename std::tuple_element_t<0, std::tuple<Stages...>>::aero_type;
  static_assert((std::is_same_v<aero_type, typename Stages::aero_type> && ...),
                "all members of a parallel group must share one aero model type");
  static constexpr std::size_t max_phases = 2 * size;

  hana::tuple<Stages...> stages;
  std::array<double, size> ignition_delay{};  ///< [s] after the element's start

  [[nodiscard]] double mass() const {
    return hana::fold_left(stages, 0.0, [](double acc, const auto& s) { return acc + s.mass(); });
  }
  void validate(const label& who) const {
    int k = 0;
    hana::for_each(stages, [&](const auto& s) {
      const label w = who.at("member", k);
      s.validate(w);
      check::non_negative(w / "ignition_delay", ignition_delay[k]);
      ++k;
    });
    const double first = *std::min_element(ignition_delay.begin(), ignition_delay.end());
    if (first != 0.0)
      throw invalid_input((who / "ignition_delay(min)").str(), first,
                          "0 for at least one member (the group starts with an ignition)");
  }

  template <class Emit>
  void for_each_phase(Emit&& emit) const {
    std::array<detail::group_member<aero_type>, size> m{};
    std::size_t k = 0;
    hana::for_each(stages, [&](const auto& s) {
      m[k].ignition = ignition_delay[k];
      m[k].burnout = ignition_delay[k] + s.burn_time();
      m[k].dry = s.dry_mass();
      m[k].aero = &s.aero;
      m[k].engine.add(s.engine);
      m[k].id = static_cast<int>(k);
      ++k;
    });
    detail::emit_group_phases(m, size, emit);
  }
};

/// A restartable (liquid) stage: a first burn, a coast, a second burn; its dry mass is dropped once, after the
/// second burn. Each burn has its own propellant load and burn time (its own mass flow); the Isp is the engine's.
/// The second burn may be cut off early (`cutoff`, as for burn<>): its unburnt propellant stays in the stage.
template <class Stage>
struct restart {
  static_assert(Stage::engine_kind::restartable, "only a stage with a restartable (liquid) engine can restart");
  using stage_type = Stage;
  static constexpr std::size_t max_phases = 3;
  Stage stage;                      ///< stage.propellant.mass = total of both burns
  double first_burn_propellant = 0; ///< [kg]
  double first_burn_time = 0;       ///< [s]
  double coast_duration = 0;        ///< [s]
  double second_burn_time = 0;      ///< [s] to depletion
  double cutoff = 0;                ///< [s] second-burn cut-off after its ignition; 0: to depletion

  [[nodiscard]] double mass() const noexcept { return stage.mass(); }
  [[nodiscard]] double second_burn_propellant() const noexcept { return stage.propellant.mass - first_burn_propellant; }
  [[nodiscard]] double second_burn_mass_flow() const noexcept { return second_burn_propellant() / second_burn_time; }
  /// [s] how long the second burn lasts: to cut-off, or to depletion.
  [[nodiscard]] double burn_duration() const noexcept { return cutoff > 0.0 ? cutoff : second_burn_time; }
  /// [kg] propellant left at the second burn's cut-off.
  [[nodiscard]] double unburnt_propellant() const noexcept {
    return cutoff > 0.0 ? second_burn_propellant() - second_burn_mass_flow() * cutoff : 0.0;
  }
  void validate(const label& who) const {
    stage.validate(who);
    check::positive(who / "first_burn_propellant", first_burn_propellant);
    check::positive(who / "second_burn_propellant", second_burn_propellant());
    check::positive(who / "first_burn_time", first_burn_time);
    check::positive(who / "second_burn_time", second_burn_time);
    check::non_negative(who / "coast_duration", coast_duration);
    if (cutoff != 0.0) detail::check_cutoff(who / "final_burn_time", cutoff, second_burn_time);
  }
  [[nodiscard]] thrust_state burn_thrust(double propellant, double time) const noexcept {
    propulsion::engine<typename Stage::engine_kind> e = stage.engine;
    e.mass_flow = propellant / time;
    thrust_state th;
    th.add(e);
    return th;
  }
  template <class Emit>
  void for_each_phase(Emit&& emit) const {
    using A = typename Stage::aero_type;
    emit(phase<A>{first_burn_time, burn_thrust(first_burn_propellant, first_burn_time), &stage.aero, 0.0,
                  event_kind::burnout, 0});
    emit(phase<A>{coast_duration, {}, &stage.aero, 0.0, event_kind::coast_end, 0});  // even when 0 s long
    emit(phase<A>{burn_duration(), burn_thrust(second_burn_propellant(), second_burn_time), &stage.aero,
                  stage.dry_mass() + unburnt_propellant(), cutoff > 0.0 ? event_kind::cutoff : event_kind::burnout, 1});
  }
};

/// Which element an element type is: a parallel group, a restartable stage (the mission layer asks by type, not by
/// probing for a member). vehicle::is_sequence_v (vehicle/sequence.hpp) says the same of a sequence.
template <class E>
inline constexpr bool is_parallel_v = false;
template <class... Stages>
inline constexpr bool is_parallel_v<parallel<Stages...>> = true;
template <class E>
inline constexpr bool is_restart_v = false;
template <class Stage>
inline constexpr bool is_restart_v<restart<Stage>> = true;

/// The coast duration of an element that has one (a coast, or a restartable stage's coast between its burns):
/// what the optimisers vary. `has_coast_v<E>` says whether E has one.
[[nodiscard]] inline double& coast_duration(coast& e) noexcept { return e.duration; }
template <class Stage>
[[nodiscard]] double& coast_duration(restart<Stage>& e) noexcept {
  return e.coast_duration;
}
template <class E>
inline constexpr bool has_coast_v = requires(E& e) { coast_duration(e); };

/// The full duration of an element's last burn, to depletion: the upper bound of its cut-off.
template <class Stage>
[[nodiscard]] double final_burn_time(const burn<Stage>& e) noexcept {
  return e.stage.burn_time();
}
template <class Stage>
[[nodiscard]] double final_burn_time(const restart<Stage>& e) noexcept {
  return e.second_burn_time;
}
/// Cuts the last burn off after `t` seconds (t = the full burn time: to depletion). The propellant left unburnt
/// stays propellant (the margin, jettisoned with the stage); the dry mass and the lift-off mass do not change.
/// Throws invalid_input naming final_burn_time unless 0 < t <= the burn time to depletion.
template <class E>
  requires requires(E& e) { e.cutoff; }
void set_final_burn_time(E& e, double t) {
  const double full = final_burn_time(e);
  detail::check_cutoff("final_burn_time", t, full);
  e.cutoff = t < full ? t : 0.0;
}

}  // namespace lvtraj::vehicle
