#pragma once
/// \file vehicle::sequence: one flight element whose topology is run-time data with a compile-time capacity, so
/// that every vehicle of a family (read from a mission deck, deck/) is one C++ type: `launch_vehicle<sequence<>>`.
///
/// The family (the capacity's template parameters): 1 to MaxStages serial stages, each burning once (burn<>, to
/// depletion or to a cut-off) or, with a liquid engine, twice with a coast between (restart<>); an unpowered coast
/// between any two stages; 0 to MaxGroups booster groups, each of `count` identical boosters lit at lift-off or
/// air-lit at a given time, burning beside the first stage and jettisoned at their burnout (the group algorithm of
/// parallel<>); solid or liquid engines (run-time data). Every stage, booster and coast carries one aero type
/// (aero::drag_curve: a constant C_D S or a C_D(Mach) table). A shape outside this family is refused with an
/// lvtraj::invalid_input that says what is supported.
///
/// The sub-phases are those the equivalent type list emits, computed by the same element code (burn<>, restart<>,
/// the group algorithm of parallel<>): a sequence flies what the type list flies. Nothing is allocated: stages,
/// groups and coasts live in fixed-size arrays.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>

#include "lvtraj/aero/drag.hpp"
#include "lvtraj/vehicle/vehicle.hpp"

namespace lvtraj::vehicle {

/// The engine-kind tag of a sequence's stages: solid or liquid is run-time data (engine_type), checked where it
/// matters (only a liquid engine restarts).
struct run_time_engine_kind {
  static constexpr bool restartable = true;  // checked at run time: sequence::validate
  static constexpr const char* name = "solid motor or liquid engine (run-time)";
};

enum class engine_type { solid, liquid };

[[nodiscard]] constexpr const char* to_string(engine_type e) noexcept {
  return e == engine_type::solid ? "solid" : "liquid";
}

/// An unpowered arc of a sequence, with its own aerodynamics (default: none).
template <class Aero>
struct sequence_coast {
  double duration = 0.0;  ///< [s]
  Aero aero{};
};

template <class Aero = aero::drag_curve<16>, std::size_t MaxStages = 5, std::size_t MaxGroups = 2>
struct sequence {
  static_assert(MaxStages >= 1, "a sequence needs room for a stage");
  using aero_type = Aero;
  using stage_type = stage<run_time_engine_kind, Aero>;
  using burn_type = burn<stage_type>;
  using restart_type = restart<stage_type>;
  static constexpr std::size_t max_stages = MaxStages;
  static constexpr std::size_t max_booster_groups = MaxGroups;
  /// The first stage with its booster groups: up to two sub-phases per member (ignition, burnout); each later
  /// stage: up to three (a restart) and the coast before it.
  static constexpr std::size_t max_phases = 2 * (1 + MaxGroups) + 4 * (MaxStages - 1);

  struct serial_stage {
    engine_type engine = engine_type::liquid;
    std::variant<burn_type, restart_type> flight{};    ///< how it burns: once, or twice with a coast between
    std::optional<sequence_coast<Aero>> coast_after{};  ///< an unpowered arc between it and the next stage
  };
  struct booster_group {
    engine_type engine = engine_type::solid;
    stage_type booster{};        ///< one of the identical boosters
    int count = 1;               ///< how many
    double ignition_time = 0.0;  ///< [s] after lift-off (0: ground-lit; > 0: air-lit)
  };

  /// A stage from a row of the paper's tables (make_stage), its constant C_D S as the drag curve.
  [[nodiscard]] static stage_type make_stage(const table_row& row, const label& who = "stage") {
    const auto s = vehicle::make_stage<run_time_engine_kind>(row, who);
    return {s.structure_, s.propellant, s.engine, Aero::constant(s.aero.cd_s, s.aero.cl_alpha_s)};
  }

  std::array<serial_stage, MaxStages> stages{};
  std::size_t num_stages = 0;
  std::array<booster_group, MaxGroups> groups{};
  std::size_t num_groups = 0;
  /// The stage whose coast the optimisers vary (coast_duration(): its coast_after, or its restart's coast);
  /// -1: the vehicle's only coast.
  int free_coast_stage = -1;

  /// Appends a stage burning once, to depletion.
  /// \throws lvtraj::invalid_input beyond MaxStages stages
  sequence& add_stage(engine_type e, const stage_type& s) {
    next_stage().engine = e;
    stages[num_stages++].flight = burn_type{s};
    return *this;
  }
  /// Appends a restartable stage: a first burn of `first_burn_propellant` [kg] in `first_burn_time` [s], a coast of
  /// `coast` [s], a second burn of the rest of s's propellant in `second_burn_time` [s] (restart<>).
  /// \throws lvtraj::invalid_input beyond MaxStages stages
  sequence& add_restart_stage(engine_type e, const stage_type& s, double first_burn_propellant, double first_burn_time,
                              double coast, double second_burn_time) {
    next_stage().engine = e;
    stages[num_stages++].flight = restart_type{s, first_burn_propellant, first_burn_time, coast, second_burn_time};
    return *this;
  }
  /// A coast of `duration` [s] after the last stage appended (before the next one).
  /// \throws lvtraj::invalid_input before any stage, or a second coast after the same stage
  sequence& add_coast(double duration, const Aero& a = {}) {
    if (num_stages == 0) throw invalid_input("sequence.coast(stage)", 0.0, "after a stage: a coast lies between two stages");
    auto& c = stages[num_stages - 1].coast_after;
    if (c) throw invalid_input("sequence.coast(stage)", static_cast<double>(num_stages - 1), "one coast between two stages");
    c = sequence_coast<Aero>{duration, a};
    return *this;
  }
  /// A group of `count` identical boosters `one`, lit `ignition_time` [s] after lift-off, burning beside stage 0.
  /// \throws lvtraj::invalid_input beyond MaxGroups groups
  sequence& add_booster_group(engine_type e, const stage_type& one, int count, double ignition_time) {
    if (num_groups >= MaxGroups)
      throw invalid_input("sequence.booster_groups(count)", static_cast<double>(num_groups + 1),
                          "at most " + std::to_string(MaxGroups) + " booster groups (the supported shape)");
    groups[num_groups++] = booster_group{e, one, count, ignition_time};
    return *this;
  }

  [[nodiscard]] double mass() const {
    double m = 0.0;
    for (std::size_t k = 0; k < num_stages; ++k) m += std::visit([](const auto& b) { return b.mass(); }, stages[k].flight);
    for (std::size_t g = 0; g < num_groups; ++g) m += groups[g].count * groups[g].booster.mass();
    return m;
  }

  /// The last stage's flight (burn_type or restart_type): the one a cut-off applies to.
  [[nodiscard]] auto& last_flight() { return stages[last_index()].flight; }
  [[nodiscard]] const auto& last_flight() const { return stages[last_index()].flight; }
  /// [kg] propellant left in the last stage at its cut-off (0 when burnt to depletion).
  [[nodiscard]] double unburnt_propellant() const {
    return std::visit([](const auto& b) { return b.unburnt_propellant(); }, last_flight());
  }

  /// Throws lvtraj::invalid_input naming the first meaningless parameter or unsupported shape.
  void validate(const label& who) const {
    if (num_stages < 1 || num_stages > MaxStages)
      throw invalid_input((who / "stages(count)").str(), static_cast<double>(num_stages),
                          "1 to " + std::to_string(MaxStages) + " serial stages (the supported shape)");
    if (num_groups > MaxGroups)
      throw invalid_input((who / "booster_groups(count)").str(), static_cast<double>(num_groups),
                          "0 to " + std::to_string(MaxGroups) + " booster groups (the supported shape)");
    for (std::size_t k = 0; k < num_stages; ++k) {
      const auto& s = stages[k];
      const label w = who.at("stages", static_cast<int>(k));
      std::visit([&](const auto& b) { b.validate(w); }, s.flight);
      if (std::holds_alternative<restart_type>(s.flight)) {
        if (s.engine != engine_type::liquid)
          throw invalid_input((w / "restart").str(), 1.0, "a liquid engine (a solid motor cannot restart)");
        if (k == 0 && num_groups > 0)
          throw invalid_input((w / "restart").str(), 1.0,
                              "an upper stage (the first stage burns beside booster groups: restart is supported on stages[1] on)");
      }
      if (s.coast_after) {
        if (k + 1 == num_stages)
          throw invalid_input((w / "coast_after(duration)").str(), s.coast_after->duration,
                              "absent: coasts are supported between two stages, not after the last");
        check::non_negative(w / "coast_after" / "duration", s.coast_after->duration);
        s.coast_after->aero.validate(w / "coast_after");
      }
    }
    if (num_groups > 0 && std::get_if<burn_type>(&stages[0].flight)->cutoff != 0.0)
      throw invalid_input((who.at("stages", 0) / "final_burn_time").str(), std::get_if<burn_type>(&stages[0].flight)->cutoff,
                          "0: the first stage burns beside booster groups to depletion (a cut-off is supported on an upper stage)");
    for (std::size_t g = 0; g < num_groups; ++g) {
      const label w = who.at("booster_groups", static_cast<int>(g));
      groups[g].booster.validate(w);
      if (groups[g].count < 1)
        throw invalid_input((w / "count").str(), groups[g].count, ">= 1 identical boosters");
      check::non_negative(w / "ignition_time", groups[g].ignition_time);
    }
    if (free_coast_stage >= 0) {
      if (free_coast_stage >= static_cast<int>(num_stages) || !has_coast(stages[static_cast<std::size_t>(free_coast_stage)]))
        throw invalid_input((who / "free_coast_stage").str(), free_coast_stage,
                            "the index of a stage with a coast after it or a restart");
    } else if (free_coast_stage != -1) {
      throw invalid_input((who / "free_coast_stage").str(), free_coast_stage, "a stage index, or -1 (the only coast)");
    }
  }

  /// Emits the sub-phases in flight order; a phase's `member` is the stage index (stages[k]; for a coast, the stage
  /// before it) or num_stages + g for booster group g.
  template <class Emit>
  void for_each_phase(Emit&& emit) const {
    for (std::size_t k = 0; k < num_stages; ++k) {
      const auto& s = stages[k];
      const int id = static_cast<int>(k);
      const auto relabel = [&](phase<Aero> ph) {
        ph.member = id;
        emit(ph);
      };
      if (k == 0 && num_groups > 0) emit_first_stage_with_boosters(emit);
      else if (const auto* r = std::get_if<restart_type>(&s.flight)) r->for_each_phase(relabel);
      else std::get_if<burn_type>(&s.flight)->for_each_phase(relabel);
      // emitted even when 0 s long, so that sub-phase indices do not depend on the coast's value (as coast)
      if (s.coast_after) emit(phase<Aero>{s.coast_after->duration, {}, &s.coast_after->aero, 0.0, event_kind::coast_end, id});
    }
  }

  /// The stage whose coast is the free one: free_coast_stage, or the only stage with a coast.
  /// \throws lvtraj::invalid_input when free_coast_stage is -1 and the vehicle has no coast or more than one
  [[nodiscard]] std::size_t free_coast_index() const {
    if (free_coast_stage >= 0) return static_cast<std::size_t>(free_coast_stage);
    std::size_t k = 0;
    int found = 0;
    for (std::size_t j = 0; j < num_stages; ++j)
      if (has_coast(stages[j])) {
        k = j;
        ++found;
      }
    if (found != 1)
      throw invalid_input("sequence.free_coast_stage", -1.0,
                          "a stage index: the vehicle has " + std::to_string(found) + " coasts, not exactly one");
    return k;
  }
  /// The free coast's duration [s] (see free_coast_stage): its stage's restart coast, or the coast after it.
  [[nodiscard]] double& free_coast() {
    const std::size_t k = free_coast_index();
    auto& s = stages[k];
    if (auto* r = std::get_if<restart_type>(&s.flight)) return r->coast_duration;
    if (!s.coast_after) throw invalid_input("sequence.free_coast_stage", static_cast<double>(k), "the index of a stage with a coast after it or a restart");
    return s.coast_after->duration;
  }
  /// The sub-phase index of the free coast (where a hybrid method's vacuum part starts).
  [[nodiscard]] std::size_t free_coast_phase() const {
    const int k = static_cast<int>(free_coast_index());
    std::size_t phase = 0, at = max_phases;
    for_each_phase([&](const auto& ph) {
      if (at == max_phases && ph.end == event_kind::coast_end && ph.member == k) at = phase;
      ++phase;
    });
    return at;
  }
  /// How many leading sub-phases fly the first stage with its booster groups, up to the first stage's burnout (a
  /// coast after it not included): the pitch program's knot pitch_knot::first_stage_end is at their end.
  [[nodiscard]] std::size_t first_stage_phase_count() const {
    std::size_t count = 0;
    bool in_first_stage = true;
    for_each_phase([&](const auto& ph) {
      const bool of_first_stage = (ph.member == 0 || ph.member >= static_cast<int>(num_stages)) && ph.end != event_kind::coast_end;
      if (in_first_stage && of_first_stage) ++count;
      else in_first_stage = false;
    });
    return count;
  }

 private:
  [[nodiscard]] static bool has_coast(const serial_stage& s) noexcept {
    return s.coast_after.has_value() || std::holds_alternative<restart_type>(s.flight);
  }
  serial_stage& next_stage() {
    if (num_stages >= MaxStages)
      throw invalid_input("sequence.stages(count)", static_cast<double>(num_stages + 1),
                          "at most " + std::to_string(MaxStages) + " serial stages (the supported shape)");
    stages[num_stages] = serial_stage{};
    return stages[num_stages];
  }
  [[nodiscard]] std::size_t last_index() const {
    if (num_stages == 0) throw invalid_input("sequence.stages(count)", 0.0, ">= 1");
    return num_stages - 1;
  }

  /// Stage 0 with the booster groups beside it: parallel<>'s group algorithm, a group of n boosters being one
  /// member with n times one booster's thrust, exit area, mass flow and dry mass.
  template <class Emit>
  void emit_first_stage_with_boosters(Emit& emit) const {
    std::array<detail::group_member<Aero>, 1 + MaxGroups> m{};
    const stage_type& core = std::get_if<burn_type>(&stages[0].flight)->stage;
    m[0].burnout = core.burn_time();
    m[0].dry = core.dry_mass();
    m[0].aero = &core.aero;
    m[0].engine.add(core.engine);
    m[0].id = 0;
    for (std::size_t g = 0; g < num_groups; ++g) {
      const auto& grp = groups[g];
      const double n = grp.count;
      auto& b = m[1 + g];
      b.ignition = grp.ignition_time;
      b.burnout = grp.ignition_time + grp.booster.burn_time();
      b.dry = n * grp.booster.dry_mass();
      b.aero = &grp.booster.aero;
      b.engine.add(grp.booster.engine);
      b.engine.vacuum_thrust *= n;
      b.engine.exit_area *= n;
      b.engine.mass_flow *= n;
      b.id = static_cast<int>(num_stages + g);
    }
    detail::emit_group_phases(m, 1 + num_groups, emit);
  }
};

/// Whether an element type is a sequence<> (as vehicle::is_parallel_v, vehicle/elements.hpp).
template <class E>
inline constexpr bool is_sequence_v = false;
template <class A, std::size_t S, std::size_t G>
inline constexpr bool is_sequence_v<sequence<A, S, G>> = true;

/// The free coast of a sequence (sequence::free_coast_stage): what coast_variable<I> varies.
template <class A, std::size_t S, std::size_t G>
[[nodiscard]] double& coast_duration(sequence<A, S, G>& e) {
  return e.free_coast();
}
/// The full duration of a sequence's last burn, to depletion: the upper bound of its cut-off.
template <class A, std::size_t S, std::size_t G>
[[nodiscard]] double final_burn_time(const sequence<A, S, G>& e) {
  return std::visit([](const auto& b) { return final_burn_time(b); }, e.last_flight());
}
/// Cuts a sequence's last burn off after `t` seconds (as set_final_burn_time for burn<> and restart<>).
/// \throws lvtraj::invalid_input when the last stage is the first one burning beside booster groups, or unless
/// 0 < t <= its burn time to depletion
template <class A, std::size_t S, std::size_t G>
void set_final_burn_time(sequence<A, S, G>& e, double t) {
  if (e.num_stages == 1 && e.num_groups > 0)
    throw invalid_input("final_burn_time", t, "an upper stage to cut off (the only stage burns beside booster groups)");
  std::visit([t](auto& b) { set_final_burn_time(b, t); }, e.last_flight());
}

/// The vehicle every mission deck builds: one type for every deck.
using sequence_vehicle = launch_vehicle<sequence<>>;

}  // namespace lvtraj::vehicle
