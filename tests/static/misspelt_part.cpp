// A compile-fail test: a problem made with a vehicle part whose apply() is misspelt must not compile (CTest
// static_misspelt_part_rejected expects the compiler's diagnostic; with LVTRAJ_SPELT_RIGHT it compiles).
#include <array>
#include <string_view>

#include "lvtraj/mission/problem.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;

/// The payload [kg], as mission::payload_variable, spelt wrong unless LVTRAJ_SPELT_RIGHT.
struct payload_part {
  static constexpr mission::control_kind kind = mission::control_kind::vehicle;
  static constexpr int size = 1;
  template <class V> std::array<double, 1> lower(const V&) const { return {0.0}; }
  template <class V> std::array<double, 1> upper(const V&) const { return {1e4}; }
  template <class V> std::array<double, 1> scale(const V&) const { return {100.0}; }
  static std::string_view name(int) { return "payload_kg"; }
#ifdef LVTRAJ_SPELT_RIGHT
  template <class V> void apply(const double* x, V& v) const { v.payload_mass = x[0]; }
#else
  template <class V> void aply(const double* x, V& v) const { v.payload_mass = x[0]; }
#endif
};

using problem = mission::trajectory_problem<dynamics::inertial_orbit_plane, vehicles::vls1::type, atmosphere::us76,
                                            mission::controls<payload_part, mission::polynomial_pitch_program>,
                                            mission::circular_orbit, mission::maximum_payload>;

}  // namespace

int variables_of_the_problem() { return problem::num_variables; }
