#pragma once
/// \file The steering parts of a control parameterisation (models mission::steering_part, see
/// mission/concepts/control_part.hpp): the paper's polynomial pitch program, the costate-free vacuum law, any
/// parameterised law (law_program) and two of them chained over the flight's sub-phases (phased_program).
#include <algorithm>
#include <array>
#include <concepts>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <boost/hana.hpp>

#include "lvtraj/control/by_phase.hpp"
#include "lvtraj/control/costate_free.hpp"
#include "lvtraj/control/polynomial_pitch.hpp"
#include "lvtraj/core/error.hpp"
#include "lvtraj/core/units.hpp"
#include "lvtraj/mission/concepts/control_part.hpp"
#include "lvtraj/simulate/initial_condition.hpp"
#include "lvtraj/vehicle/sequence.hpp"  // vehicle::is_sequence_v

namespace lvtraj::mission {

/// Where the pitch program's first knot t_b1 sits.
enum class pitch_knot {
  first_burnout,   ///< the end of the first sub-phase (VLS-1's 1st stage; Ariane 5's booster separation)
  first_stage_end  ///< the end of the first stage with its boosters: a type list's first element (Ariane 5's
                   ///< parallel core and boosters: the core's burnout, the boosters long gone), a sequence's stage
                   ///< 0 and its booster groups (vehicle::sequence::first_stage_phase_count)
};

/// The paper's pitch program (Eq. 24, control::polynomial_pitch) with free beta1, beta2, beta3 [rad]; the vertical
/// rise is fixed, t_b1 is at the chosen knot and t_bf at the end of the program's last sub-phase (`phases`: by
/// default every sub-phase of the configured vehicle; under phased_program, those before the next law's segment).
struct polynomial_pitch_program {
  static constexpr control_kind kind = control_kind::steering;
  using steering_type = control::polynomial_pitch;
  static constexpr bool differentiable = true;  ///< law_of() in any scalar
  static constexpr bool spans_phases = true;    ///< `phases`: a phased_program ends it where its next law starts
  static constexpr int size = 3;
  static constexpr std::size_t every_phase = std::numeric_limits<std::size_t>::max();
  double vertical_rise = 0.0;  ///< [s] t_v
  pitch_knot knot = pitch_knot::first_burnout;
  std::array<double, 3> min{0.0, 0.0, -std::numbers::pi / 2};  ///< beta1 (initial rate), beta2 (pitch at t_b1), beta3
  std::array<double, 3> max{std::numbers::pi, std::numbers::pi / 2, std::numbers::pi / 2};
  std::size_t phases = every_phase;  ///< the sub-phases the program flies: t_bf is the end of the last of them

  template <class V> [[nodiscard]] std::array<double, 3> lower(const V&) const { return min; }
  template <class V> [[nodiscard]] std::array<double, 3> upper(const V&) const { return max; }
  template <class V> [[nodiscard]] std::array<double, 3> scale(const V&) const { return {0.1, 0.1, 0.1}; }  // rad
  [[nodiscard]] static std::string_view name(int k) noexcept {
    constexpr std::array<std::string_view, 3> n{"beta1_rad", "beta2_rad", "beta3_rad"};
    return n[static_cast<std::size_t>(k)];
  }
  template <class V>
  [[nodiscard]] steering_type law(const double* x, const V& v, const std::optional<simulate::initial_condition>& start) const {
    return law_of(x, v, [](const auto& ph, std::size_t) { return ph.duration; }, start);
  }
  /// The law for parameters x of scalar P on the vehicle v whose k-th sub-phase `ph` lasts `duration(ph, k)` (a P):
  /// t_b1 and t_bf are sums of sub-phase durations (with dual numbers, they carry a coast's derivative). The start
  /// (every steering part's law_of takes it, mission/sensitivity.hpp) does not enter.
  template <class P, class V, class Duration, class Start>
  [[nodiscard]] control::basic_polynomial_pitch<P> law_of(const P* x, const V& v, Duration&& duration, const Start&) const {
    // how many leading sub-phases end at t_b1
    std::size_t knot_phases = 1;
    if (knot == pitch_knot::first_stage_end) {
      const auto& first = v.template element<0>();
      if constexpr (vehicle::is_sequence_v<std::decay_t<decltype(first)>>) knot_phases = first.first_stage_phase_count();
      else {
        knot_phases = 0;
        first.for_each_phase([&](const auto&) { ++knot_phases; });
      }
    }
    P t_b1 = 0.0, t = 0.0;
    std::size_t k = 0;
    boost::hana::for_each(v.elements, [&](const auto& el) {
      el.for_each_phase([&](const auto& ph) {
        if (k < phases) t += duration(ph, k);
        if (++k == knot_phases) t_b1 = t;
      });
    });
    return {P(vertical_rise), t_b1, t, x[0], x[1], x[2]};
  }
};

/// The costate-free vacuum law (control::costate_free) from the flight's start state, with free beta_0 [rad] and
/// the scaled zhat_0 (notes: z_0 = r_0 v_0 zhat_0 / cos^2 beta_0). Needs a resumed start (mission/start.hpp).
struct costate_free_program {
  static constexpr control_kind kind = control_kind::steering;
  using steering_type = control::costate_free;
  static constexpr bool differentiable = true;  ///< law_of() in any scalar
  static constexpr bool spans_phases = false;
  static constexpr int size = 2;
  std::array<double, 2> min{-10.0 * units::deg, -3.0};  ///< zhat_0 = -1 holds beta horizontal, -2 fixes it inertially
  std::array<double, 2> max{40.0 * units::deg, 0.0};

  template <class V> [[nodiscard]] std::array<double, 2> lower(const V&) const { return min; }
  template <class V> [[nodiscard]] std::array<double, 2> upper(const V&) const { return max; }
  template <class V> [[nodiscard]] std::array<double, 2> scale(const V&) const { return {0.1, 0.1}; }
  [[nodiscard]] static std::string_view name(int k) noexcept { return k == 0 ? "beta0_rad" : "zhat0"; }
  /// The law at the start state c (r_0 and the horizontal inertial speed v_0 there), of scalar S (double, or a dual
  /// number: then beta_0, zhat_0 and the state carry their derivatives into z_0).
  template <class S>
  [[nodiscard]] static control::basic_costate_free<S> law_at(const dynamics::basic_cartesian_state<S>& c, const S& beta0,
                                                             const S& zhat0) {
    using std::sqrt;
    const S r0 = c.position.norm();
    const S u0 = c.velocity.dot(c.position) / r0;
    const S v0_squared = c.velocity.squaredNorm() - u0 * u0;
    return control::basic_costate_free<S>::from_scaled(beta0, zhat0, r0, value(v0_squared) > 0.0 ? S(sqrt(v0_squared)) : S(0.0));
  }
  [[nodiscard]] static steering_type law_at(const simulate::initial_condition& ic, double beta0, double zhat0) {
    return law_at(ic.state, beta0, zhat0);
  }
  template <class V>
  [[nodiscard]] steering_type law(const double* x, const V& v, const std::optional<simulate::initial_condition>& start) const {
    return law_of(x, v, nullptr, start);
  }
  /// The law for parameters x of scalar P from the start `start` of the same scalar (mission/sensitivity.hpp).
  template <class P, class V, class Duration>
  [[nodiscard]] control::basic_costate_free<P> law_of(const P* x, const V&, Duration&&,
                                                      const std::optional<simulate::basic_initial_condition<P>>& start) const {
    if (!start) throw invalid_input("costate_free_program.start", 0.0, "a resumed flight (the law starts in vacuum)");
    return law_at(start->state, x[0], x[1]);
  }
};

/// Any control::parameterised law as a steering part: x is the law's own parameter layout (control/steering.hpp:
/// angle_table's node angles, linear_tangent's four, primer_vector's five), built by `make(x_span)`, which carries
/// the law's fixed settings (node times, a vertical rise). Bounds and typical sizes are given per parameter.
/// \tparam Make a callable (std::span<const double>) -> Law, e.g. a lambda capturing the node times; one that is
///   a template on the span's scalar (gto_demo's) makes the part differentiable: law_of() in dual numbers
template <control::parameterised Law, class Make>
struct law_program {
  static constexpr control_kind kind = control_kind::steering;
  using steering_type = Law;
  /// Whether `make` takes a span of any scalar (asked with long double), so that law_of() gives a dual law.
  static constexpr bool differentiable = std::invocable<const Make&, std::span<const long double>>;
  static constexpr bool spans_phases = false;
  static constexpr int size = static_cast<int>(Law::parameter_count);
  Make make;
  std::array<double, Law::parameter_count> min{}, max{}, typical{};

  template <class V> [[nodiscard]] std::array<double, Law::parameter_count> lower(const V&) const { return min; }
  template <class V> [[nodiscard]] std::array<double, Law::parameter_count> upper(const V&) const { return max; }
  template <class V> [[nodiscard]] std::array<double, Law::parameter_count> scale(const V&) const { return typical; }
  [[nodiscard]] static std::string name(int k) { return Law::parameter_name(static_cast<std::size_t>(k)); }
  template <class V>
  [[nodiscard]] steering_type law(const double* x, const V&, const std::optional<simulate::initial_condition>&) const {
    return make(std::span<const double>(x, Law::parameter_count));
  }
  /// The law for parameters of scalar P (a dual number: mission/sensitivity.hpp), when `make` takes a span of P.
  template <class P, class V, class Duration, class Start>
  [[nodiscard]] auto law_of(const P* x, const V&, Duration&&, const Start&) const
      -> decltype(make(std::span<const P>(x, Law::parameter_count))) {
    return make(std::span<const P>(x, Law::parameter_count));
  }
};
template <class Law, class Make>
[[nodiscard]] law_program<Law, Make> make_law_program(Make make, const std::array<double, Law::parameter_count>& min,
                                                      const std::array<double, Law::parameter_count>& max,
                                                      const std::array<double, Law::parameter_count>& typical) {
  return {std::move(make), min, max, typical};
}

/// Two steering parts chained over the flight's sub-phases (control::by_phase): First flies from lift-off, Second
/// from sub-phase `second_from` on (its law's time starts there). x = [First's variables, Second's]. A First that
/// spans sub-phases (polynomial_pitch_program: its `phases`) is told that its segment ends where Second's starts,
/// so the polynomial pitch's t_bf is Second's start (for VLS-1 with the linear tangent in its last stage: the end
/// of the coast before it, which a free coast moves, as it moves the paper's t_bf).
template <steering_part First, steering_part Second>
struct phased_program {
  static constexpr control_kind kind = control_kind::steering;
  using steering_type = control::by_phase<typename First::steering_type, typename Second::steering_type>;
  static constexpr bool differentiable = false;  ///< no law_of(): a chained law is not replayed (simulate/sensitivity.hpp)
  static constexpr bool spans_phases = false;
  static constexpr int size = First::size + Second::size;
  First first;
  Second second;
  std::size_t second_from = 1;  ///< the first sub-phase of Second's segment (> 0)

  /// \throws lvtraj::invalid_input when second_from is 0 (First would fly no sub-phase)
  phased_program(First a, Second b, std::size_t from) : first(std::move(a)), second(std::move(b)), second_from(from) {
    if (from == 0) throw invalid_input("phased_program.second_from", 0.0, "> 0 (the first law flies from lift-off)");
    if constexpr (First::spans_phases) first.phases = from;
  }

  template <class V> [[nodiscard]] std::array<double, size> lower(const V& v) const { return joined(first.lower(v), second.lower(v)); }
  template <class V> [[nodiscard]] std::array<double, size> upper(const V& v) const { return joined(first.upper(v), second.upper(v)); }
  template <class V> [[nodiscard]] std::array<double, size> scale(const V& v) const { return joined(first.scale(v), second.scale(v)); }
  [[nodiscard]] std::string name(int k) const {
    return k < First::size ? std::string(first.name(k)) : std::string(second.name(k - First::size));
  }
  template <class V>
  [[nodiscard]] steering_type law(const double* x, const V& v, const std::optional<simulate::initial_condition>& start) const {
    return control::make_by_phase({0, second_from}, first.law(x, v, start), second.law(x + First::size, v, start));
  }

 private:
  [[nodiscard]] static std::array<double, size> joined(const std::array<double, First::size>& a,
                                                       const std::array<double, Second::size>& b) {
    std::array<double, size> out{};
    std::copy(a.begin(), a.end(), out.begin());
    std::copy(b.begin(), b.end(), out.begin() + First::size);
    return out;
  }
};

static_assert(steering_part<polynomial_pitch_program> && steering_part<costate_free_program>);

}  // namespace lvtraj::mission
