// Compile-time tests (mp-units style): if this file compiles, the properties hold.
#include <gtest/gtest.h>

#include <boost/hana.hpp>
#include <type_traits>

#include "lvtraj/atmosphere/exponential.hpp"
#include "lvtraj/atmosphere/selectable.hpp"
#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/atmosphere/vacuum.hpp"
#include "lvtraj/control/angle_table.hpp"
#include "lvtraj/control/by_phase.hpp"
#include "lvtraj/control/costate_free.hpp"
#include "lvtraj/control/inertial_plane_table.hpp"
#include "lvtraj/control/linear_tangent.hpp"
#include "lvtraj/control/pitch_table.hpp"
#include "lvtraj/control/polynomial_pitch.hpp"
#include "lvtraj/control/primer_vector.hpp"
#include "lvtraj/dispersion/atmosphere.hpp"
#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/dynamics/planet_fixed.hpp"
#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/mission/sensitivity.hpp"
#include "lvtraj/simulate/rhs.hpp"
#include "lvtraj/missions/gto_demo.hpp"
#include "lvtraj/vehicles/vls1.hpp"

#include "payload_part.hpp"

namespace {

using namespace lvtraj;
namespace hana = boost::hana;

// A vehicle type list has the stages it was built from.
using vls1_t = vehicles::vls1::type;
static_assert(hana::length(vls1_t::element_types) == hana::size_c<5>);
static_assert(vls1_t::element_types[hana::size_c<0>] == hana::type_c<vehicle::burn<vehicle::solid_stage>>);
static_assert(vls1_t::element_types[hana::size_c<3>] == hana::type_c<vehicle::coast>);
static_assert(vls1_t::max_events == 3 + 5);

using ariane_like = vehicle::launch_vehicle<vehicle::parallel<vehicle::liquid_stage, vehicle::solid_stage>,
                                            vehicle::burn<vehicle::liquid_stage>>;
static_assert(hana::length(ariane_like::element_types) == hana::size_c<2>);
static_assert(ariane_like::max_events == 3 + 4 + 1);
static_assert(std::is_same_v<vehicle::restart<vehicle::liquid_stage>::stage_type, vehicle::liquid_stage>);
// vehicle::restart<vehicle::solid_stage> does not compile: a solid motor cannot restart.
static_assert(!propulsion::solid_motor::restartable && propulsion::liquid_engine::restartable);

static_assert(atmosphere::model<atmosphere::us76> && atmosphere::model<atmosphere::exponential>);
static_assert(atmosphere::model<atmosphere::vacuum> && atmosphere::model<atmosphere::selectable>);
static_assert(atmosphere::model<dispersion::scaled_density<atmosphere::us76, 4>>);
static_assert(control::steering_law<control::polynomial_pitch> && control::steering_law<control::pitch_table<3>>);
static_assert(control::steering_law<control::angle_table<3>> && control::steering_law<control::inertial_plane_table<3>>);
static_assert(control::steering_law<control::linear_tangent> && control::steering_law<control::primer_vector>);
static_assert(control::steering_law<control::costate_free> && control::steering_law<control::costate_free_scaled>);
static_assert(control::steering_law<control::by_phase<control::angle_table<3>, control::primer_vector>>);
static_assert(dynamics::formulation<dynamics::cartesian> && dynamics::formulation<dynamics::inertial_orbit_plane> &&
              dynamics::formulation<dynamics::planet_fixed>);

// Each formulation's right-hand side instantiates for a Scalar other than double.
template <class F>
constexpr bool rhs_instantiates_for_long_double() {
  using rhs = simulate::phase_rhs<F, atmosphere::us76, aero::constant_drag_area, control::polynomial_pitch>;
  using X = Eigen::Matrix<long double, rhs::n, 1>;
  return requires(const rhs& f, const X& x, X& dx, const long double& t) { f.template eval<long double>(x, dx, t); };
}
static_assert(rhs_instantiates_for_long_double<dynamics::cartesian>());
static_assert(rhs_instantiates_for_long_double<dynamics::inertial_orbit_plane>());
static_assert(rhs_instantiates_for_long_double<dynamics::planet_fixed>());

// Force instantiation (a requires-expression only checks the declaration): evaluated in the test below.
template <class F>
long double rhs_long_double() {
  using rhs = simulate::phase_rhs<F, atmosphere::us76, aero::constant_drag_area, control::polynomial_pitch>;
  const auto env = vehicles::vls1::environment();
  const vehicle::thrust_state th{1e6, 0.5, 400.0};
  const aero::constant_drag_area aero{3.0, 0.0};
  const auto steer = vehicles::vls1::paper_pitch();
  const rhs f{&env, &th, &aero, &steer, nullptr};
  Eigen::Matrix<long double, rhs::n, 1> x, dx;
  x << 6.4e6L, 0.1L, 0.2L, 1000.0L, 0.3L, 0.4L, 3e4L;
  if constexpr (std::is_same_v<F, dynamics::cartesian>) x << 6.4e6L, 1e5L, 1e5L, 100.0L, 500.0L, 300.0L, 3e4L;
  f.template eval<long double>(x, dx, 10.0L);
  return dx[F::size - 1];
}

// --- A part's misspelt member is a compile error, not a feature silently skipped --------------------------------

namespace misspelt {

/// A launch-delay part whose delay() is misspelt.
struct dealy_part : mission::payload_variable {
  static constexpr mission::control_kind kind = mission::control_kind::launch_delay;
  static double dealy(const double* x) { return x[0]; }
};
/// A steering part whose steering_type is misspelt.
struct steering_typ_part {
  static constexpr mission::control_kind kind = mission::control_kind::steering;
  using steering_typ = control::polynomial_pitch;
  static constexpr bool differentiable = false, spans_phases = false;
  static constexpr int size = 1;
  static std::string_view name(int) { return "x"; }
};
/// A steering part that spans phases but whose `phases` is misspelt.
struct phase_part : mission::law_program<control::linear_tangent, control::linear_tangent (*)(std::span<const double>)> {
  static constexpr bool spans_phases = true;
  std::size_t phase = 0;
};
/// A differentiable steering part without law_of.
struct no_law_of_part : mission::phased_program<mission::polynomial_pitch_program, mission::costate_free_program> {
  static constexpr bool differentiable = true;
};
/// A part that does not say what it is.
struct kindless_part {
  static constexpr int size = 1;
  static std::string_view name(int) { return "x"; }
  template <class V> void apply(const double*, V&) const {}
};
/// Targets: scales() misspelt; the differentiable trait missing; differentiable with residuals in double only.
struct scale_target {
  static constexpr int num_residuals = 1;
  static constexpr bool differentiable = false;
  void validate(const earth::spherical&) const {}
  [[nodiscard]] std::array<double, 1> residuals(const dynamics::cartesian_state&, double, const earth::spherical&) const { return {}; }
  [[nodiscard]] static std::array<double, 1> scale() noexcept { return {1.0}; }
};
struct undeclared_target {
  static constexpr int num_residuals = 1;
  void validate(const earth::spherical&) const {}
  [[nodiscard]] std::array<double, 1> residuals(const dynamics::cartesian_state&, double, const earth::spherical&) const { return {}; }
  [[nodiscard]] static std::array<double, 1> scales() noexcept { return {1.0}; }
};
struct double_only_target : mission::elliptic_orbit<> {
  static constexpr bool differentiable = true;
};
/// An objective whose scale() is misspelt.
struct scael_objective {
  static constexpr std::string_view name = "misspelt";
  template <class Plan, class Flight> [[nodiscard]] double value(const Plan&, const Flight&) const { return 0.0; }
  [[nodiscard]] double scael() const noexcept { return 1.0; }
};
/// A start policy whose start() is misspelt.
struct strat_policy {
  template <class F, class V, class Env>
  [[nodiscard]] mission::flight_start strat(const V&, const Env&, const simulate::options&) const { return {}; }
};
/// A formulation with a start-up chart whose singular() is misspelt.
struct singlar_formulation : dynamics::cartesian {
  static constexpr bool startup_chart = true;
  [[nodiscard]] static bool regular(const dynamics::cartesian_state&, const earth::spherical&, double) { return true; }
  template <class V> [[nodiscard]] static bool singlar(const V&, double) { return false; }
};
/// Steering laws: breakpoints declared but absent; own states with no declared start.
struct breakpointless_law : control::linear_tangent {
  static constexpr control::law_traits traits{.breakpoints = true};
};
struct unstarted_law : control::costate_free {
  static constexpr control::law_traits traits{};
};
/// An atmosphere that says it has kinks but lists none.
struct kinkless_atmosphere : atmosphere::exponential {
  static constexpr bool has_kinks = true;
};

}  // namespace misspelt

/// Whether trajectory_problem<Args...> names a problem (its constraints hold).
template <class... Args>
concept problem_of = requires { typename mission::trajectory_problem<Args...>; };

using pitch_part = mission::polynomial_pitch_program;
static_assert(mission::control_part<::misspelt::aply_payload>);  // what needs no vehicle is there
static_assert(!mission::control_part_for<::misspelt::aply_payload, vls1_t>);
static_assert(!mission::parameterisation_for<mission::controls<::misspelt::aply_payload, pitch_part>, vls1_t>);
static_assert(problem_of<dynamics::inertial_orbit_plane, vls1_t, atmosphere::us76, mission::controls<mission::payload_variable, pitch_part>,
                         mission::circular_orbit, mission::maximum_payload>);
static_assert(!problem_of<dynamics::inertial_orbit_plane, vls1_t, atmosphere::us76, mission::controls<::misspelt::aply_payload, pitch_part>,
                          mission::circular_orbit, mission::maximum_payload>);
static_assert(!mission::control_part<misspelt::dealy_part> && !mission::control_part<misspelt::steering_typ_part>);
static_assert(!mission::control_part<misspelt::phase_part> && !mission::control_part<misspelt::kindless_part>);
static_assert(mission::control_part<misspelt::no_law_of_part> && !mission::control_part_for<misspelt::no_law_of_part, vls1_t>);
// exactly one steering part
template <class... Parts>
concept controls_of = requires { typename mission::controls<Parts...>; };
static_assert(controls_of<mission::payload_variable, pitch_part>);
static_assert(!controls_of<mission::payload_variable> && !controls_of<pitch_part, mission::costate_free_program>);
static_assert(!mission::target<misspelt::scale_target> && !mission::target<misspelt::undeclared_target>);
static_assert(!mission::target<misspelt::double_only_target>);
static_assert(!mission::objective<misspelt::scael_objective>);
static_assert(!problem_of<dynamics::inertial_orbit_plane, vls1_t, atmosphere::us76, mission::controls<mission::payload_variable, pitch_part>,
                          mission::circular_orbit, misspelt::scael_objective>);
static_assert(!mission::start_policy<misspelt::strat_policy, dynamics::cartesian, vls1_t, dynamics::environment<atmosphere::us76>>);
static_assert(!problem_of<dynamics::inertial_orbit_plane, vls1_t, atmosphere::us76, mission::controls<mission::payload_variable, pitch_part>,
                          mission::circular_orbit, mission::maximum_payload, misspelt::strat_policy>);
static_assert(!dynamics::formulation<misspelt::singlar_formulation>);
static_assert(!control::steering_law<misspelt::breakpointless_law> && !control::steering_law<misspelt::unstarted_law>);
static_assert(!atmosphere::model<misspelt::kinkless_atmosphere>);

// --- The exact derivatives cover the compositions the parts' traits declare (mission/sensitivity.hpp) -----------

namespace vls1 = vehicles::vls1;
template <class P>
constexpr bool replayed = mission::replayable<P, forward_scalar<P::num_variables>>();
using direct_problem = mission::max_payload_problem<dynamics::inertial_orbit_plane, vls1_t, atmosphere::us76, vls1::coast_index>;
using tangent_part = mission::law_program<control::linear_tangent, control::linear_tangent (*)(std::span<const double>)>;
template <class Controls, class Target = mission::circular_orbit, class Start = mission::from_pad>
using vls1_problem = mission::trajectory_problem<dynamics::inertial_orbit_plane, vls1_t, atmosphere::us76, Controls, Target,
                                                 mission::maximum_payload, Start>;
static_assert(replayed<direct_problem> && replayed<missions::gto_demo::problem>);
static_assert(replayed<vls1_problem<mission::controls<mission::payload_variable, mission::costate_free_program, mission::coast_variable<3>>,
                                    mission::circular_orbit, mission::after_lower_flight<control::polynomial_pitch>>>);
static_assert(!replayed<vls1_problem<mission::controls<mission::payload_variable, tangent_part>>>);  // its maker: double only
static_assert(!replayed<vls1_problem<mission::controls<mission::payload_variable, mission::phased_program<pitch_part, tangent_part>>>>);
static_assert(!replayed<vls1_problem<mission::direct_controls<3>, mission::elliptic_orbit<mission::injection_point::at_perigee>>>);
static_assert(replayed<vls1_problem<mission::direct_controls<3>, mission::keplerian_orbit>>);
static_assert(!replayed<vls1_problem<mission::direct_controls<3>, mission::inclined<mission::circular_orbit>>>);

}  // namespace

TEST(Static, RightHandSidesRunInLongDouble) {
  EXPECT_EQ(rhs_long_double<dynamics::cartesian>(), -400.0L);
  EXPECT_EQ(rhs_long_double<dynamics::inertial_orbit_plane>(), -400.0L);
  EXPECT_EQ(rhs_long_double<dynamics::planet_fixed>(), -400.0L);
}
