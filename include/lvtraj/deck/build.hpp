#pragma once
/// \file From a validated deck::description (deck/parse.hpp) to what the kernel flies: the sequence vehicle
/// (vehicle::sequence_vehicle, one type for every deck), the environment (one atmosphere type,
/// atmosphere::selectable) and the steering as the deck gives it.
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <type_traits>
#include <utility>

#include "lvtraj/atmosphere/selectable.hpp"
#include "lvtraj/control/angle_table.hpp"
#include "lvtraj/control/inertial_plane_table.hpp"
#include "lvtraj/control/polynomial_pitch.hpp"
#include "lvtraj/deck/description.hpp"
#include "lvtraj/deck/reader.hpp"
#include "lvtraj/dynamics/environment.hpp"
#include "lvtraj/mission/controls.hpp"
#include "lvtraj/simulate/options.hpp"
#include "lvtraj/vehicle/sequence.hpp"

namespace lvtraj::deck {

using deck_vehicle = vehicle::sequence_vehicle;
using deck_environment = dynamics::environment<atmosphere::selectable>;

namespace detail {
using deck_sequence = vehicle::sequence<>;

[[nodiscard]] inline deck_sequence::stage_type make_stage(const stage_description& s, const std::string& who) {
  auto st = deck_sequence::make_stage(s.row, who);
  if (!s.aero.mach.empty()) st.aero = deck_sequence::aero_type::table(s.aero.mach, s.aero.cd, s.aero.reference_area, s.aero.cl_alpha_s, who);
  else st.aero.cl_alpha_s = s.aero.cl_alpha_s;
  return st;
}
}  // namespace detail

/// The deck's vehicle with the payload it gives.
/// \throws deck_error if the kernel refuses it (parse() has already checked every value; this is the backstop)
[[nodiscard]] inline deck_vehicle make_vehicle(const vehicle_description& d) {
  try {
    detail::deck_sequence s;
    for (std::size_t k = 0; k < d.stages.size(); ++k) {
      const auto& st = d.stages[k];
      const std::string who = "vehicle.stages[" + std::to_string(k) + "]";
      if (st.restart)
        s.add_restart_stage(st.engine, detail::make_stage(st, who), st.restart->first_burn_propellant, st.restart->first_burn_time,
                            st.restart->coast, st.restart->second_burn_time);
      else
        s.add_stage(st.engine, detail::make_stage(st, who));
      if (st.coast_after) s.add_coast(*st.coast_after);
    }
    for (std::size_t g = 0; g < d.booster_groups.size(); ++g) {
      const auto& grp = d.booster_groups[g];
      s.add_booster_group(grp.booster.engine, detail::make_stage(grp.booster, "vehicle.booster_groups[" + std::to_string(g) + "]"),
                          grp.count, grp.ignition_time);
    }
    s.free_coast_stage = d.free_coast_stage;
    deck_vehicle v = vehicle::make_vehicle(d.payload, s);
    v.payload_fairing = d.fairing;
    v.validate();
    return v;
  } catch (const invalid_input& e) {
    throw deck_error("vehicle", std::string("vehicle: the kernel refuses it: ") + e.what());
  }
}

/// The name of a part of the deck's vehicle by its sequence member index (stages[k] for k < the stage count, then
/// the booster groups): its `name` in the deck, or its JSON path ("stages[1]", "booster_groups[0]").
[[nodiscard]] inline std::string part_name(const vehicle_description& v, int member) {
  const auto n = static_cast<int>(v.stages.size());
  if (member < n) {
    const auto& s = v.stages[static_cast<std::size_t>(member)];
    return s.name.empty() ? "stages[" + std::to_string(member) + "]" : s.name;
  }
  const auto& g = v.booster_groups[static_cast<std::size_t>(member - n)];
  return g.booster.name.empty() ? "booster_groups[" + std::to_string(member - n) + "]" : g.booster.name;
}

/// The deck's planet, atmosphere, site and sidereal angle at the launch epoch.
[[nodiscard]] inline deck_environment make_environment(const environment_description& d) {
  atmosphere::selectable air;
  if (d.atmosphere == "exponential") air = atmosphere::exponential(d.sea_level_density, d.scale_height, d.temperature);
  else if (d.atmosphere == "vacuum") air = atmosphere::vacuum{};
  deck_environment env{earth::spherical(d.mu, d.radius, d.rotation_rate), air, d.site, d.greenwich_sidereal_angle};
  env.validate();
  return env;
}

/// The flights' options of the deck's optimisations: its mission tolerance, relative and absolute.
[[nodiscard]] inline simulate::options flight_options_of(const description& d) {
  simulate::options fo;
  fo.relative_tolerance = fo.absolute_tolerance = d.mission.relative_tolerance;
  return fo;
}

/// The deck's knot (mission.steering.knot) as the mission layer's.
[[nodiscard]] inline mission::pitch_knot pitch_knot_of(const steering_description& s) {
  return s.knot == "first_stage_end" ? mission::pitch_knot::first_stage_end : mission::pitch_knot::first_burnout;
}

/// The deck's polynomial pitch program at its start values (family polynomial_pitch, or a `phases` steering's first
/// phase over every sub-phase): the optimiser's law (mission::polynomial_pitch_program), t_b1 at the deck's knot,
/// t_bf at the end of the last sub-phase.
/// \throws deck_error naming the vertical rise's JSON path when the rise does not end before t_b1
[[nodiscard]] inline control::polynomial_pitch polynomial_pitch_of(const steering_description& s, const deck_vehicle& v) {
  const mission::polynomial_pitch_program program{s.vertical_rise, pitch_knot_of(s)};
  const auto law = program.law(s.beta.start.data(), v, std::nullopt);
  const std::string path = s.family == phased_family ? "mission.steering.phases[0].vertical_rise_s" : "mission.steering.vertical_rise_s";
  if (!(law.t_b1 > s.vertical_rise)) fail(path, s.vertical_rise, "< the pitch program's first knot t_b1 = " + shortest(law.t_b1) + " s (" + s.knot + ")");
  return law;
}

/// The sub-phase index (in flight order, from 0) at which the linear tangent of a `phases` steering takes over: the
/// ignition of stage s.linear_tangent_stage (its first sub-phase).
/// \throws deck_error naming mission.steering.phases[1].from_stage when it leaves the polynomial pitch fewer than two
/// sub-phases (its knot t_b1, the first burnout, must come before its end t_bf)
[[nodiscard]] inline std::size_t linear_tangent_phase_of(const steering_description& s, const deck_vehicle& v) {
  std::size_t k = 0, at = 0;
  bool found = false;
  v.element<0>().for_each_phase([&](const auto& ph) {
    if (!found && ph.member == s.linear_tangent_stage) {
      at = k;
      found = true;
    }
    ++k;
  });
  if (!found || at < 2)
    fail("mission.steering.phases[1].from_stage", s.linear_tangent_stage,
         "a stage that leaves the polynomial pitch two sub-phases or more (it starts at sub-phase " + std::to_string(at) +
             "; the pitch's knot t_b1 at the first burnout must come before its end t_bf)");
  return at;
}

/// The one table size every deck flies (families angle_table and inertial_plane_table, 2 to table_nodes nodes): a
/// table of fewer nodes is padded with nodes after its last that repeat the last values, which changes no angle (a
/// table holds its end values), so every deck's table is one type, and one optimisation problem per mission shape.
inline constexpr std::size_t table_nodes = 8;
using deck_angle_table = control::angle_table<table_nodes>;
using deck_plane_table = control::inertial_plane_table<table_nodes, true>;

/// A deck table's law from its decision vector (the law's own layout, degrees: pitch nodes, yaw nodes[, azimuth]),
/// the nodes after the deck's last (padding) taking the last node's values: their entries of x are ignored (the
/// optimiser holds them fixed, bounds min = max). One functor for both families (mission::law_program's Make).
template <class Table>
struct padded_table {
  std::array<double, table_nodes> time{};  ///< [s] the deck's node times, then the padding's (1000 s apart)
  std::size_t nodes = table_nodes;         ///< the deck's node count
  double vertical_rise = 0.0;              ///< [s]
  earth::site pad{};                       ///< inertial_plane_table: the launch site (its plane's origin)

  /// \param s a validated table steering (deck::parse), \param pad the launch site
  [[nodiscard]] static padded_table of(const steering_description& s, const earth::site& pad) {
    const std::size_t n = s.node_times.size();
    if (n < 2 || n > table_nodes) fail("mission.steering.node_times_s", json(s.node_times), "2 to " + std::to_string(table_nodes) + " node times");
    padded_table t;
    t.nodes = n;
    t.vertical_rise = s.vertical_rise;
    t.pad = pad;
    // padded nodes 1000 s apart after the last (any increasing times would do: the values are the last node's)
    for (std::size_t k = 0; k < table_nodes; ++k) t.time[k] = k < n ? s.node_times[k] : s.node_times[n - 1] + 1000.0 * static_cast<double>(k - n + 1);
    return t;
  }
  /// x with every padded node's pitch and yaw replaced by the deck's last node's.
  [[nodiscard]] std::array<double, Table::parameter_count> padded(std::span<const double> x) const {
    std::array<double, Table::parameter_count> y{};
    for (std::size_t k = 0; k < Table::parameter_count; ++k) y[k] = x[k];
    for (std::size_t k = nodes; k < table_nodes; ++k) {
      y[k] = x[nodes - 1];                              // pitch
      y[table_nodes + k] = x[table_nodes + nodes - 1];  // yaw
    }
    return y;
  }
  [[nodiscard]] Table operator()(std::span<const double> x) const {
    if constexpr (std::is_same_v<Table, deck_angle_table>) return Table::from_parameters(time, padded(x), vertical_rise);
    else return Table::from_parameters(time, padded(x), vertical_rise, pad);
  }
  /// The deck's start values and bounds in the law's layout (degrees); the padding's entries fixed at the last
  /// node's start value.
  struct parameter_box {
    std::array<double, Table::parameter_count> start{}, min{}, max{};
  };
  [[nodiscard]] parameter_box box(const steering_description& s) const {
    parameter_box b;
    for (std::size_t k = 0; k < table_nodes; ++k) {
      const std::size_t j = k < nodes ? k : nodes - 1;
      const bool pad_node = k >= nodes;
      for (const auto& [offset, values] : {std::pair{std::size_t{0}, &s.pitch}, std::pair{table_nodes, &s.yaw}}) {
        b.start[offset + k] = values->start[j];
        b.min[offset + k] = pad_node ? values->start[j] : values->min[j];
        b.max[offset + k] = pad_node ? values->start[j] : values->max[j];
      }
    }
    if constexpr (Table::parameter_count > 2 * table_nodes) {
      b.start.back() = s.azimuth.start;
      b.min.back() = s.azimuth.min;
      b.max.back() = s.azimuth.max;
    }
    return b;
  }
};

/// The deck's pitch-and-yaw table at its start values (family angle_table), padded to table_nodes nodes.
[[nodiscard]] inline deck_angle_table angle_table_of(const steering_description& s) {
  const auto t = padded_table<deck_angle_table>::of(s, {});
  return t(t.box(s).start);
}

/// The deck's table about the fixed inertial plane at its start values (family inertial_plane_table).
[[nodiscard]] inline deck_plane_table plane_table_of(const steering_description& s, const earth::site& pad) {
  const auto t = padded_table<deck_plane_table>::of(s, pad);
  return t(t.box(s).start);
}

}  // namespace lvtraj::deck
