#pragma once
/// \file Control parameterisations: the decision vector x, cut into parts (models mission::control_part, see
/// mission/concepts/control_part.hpp). Each part declares its kind: vehicle parts change the vehicle flown
/// (payload, a coast, the final burn's cut-off), a launch-delay part moves the epoch, and exactly one steering part
/// turns its slice into the steering law. `controls<Parts...>` lays the parts out in the order given
/// (x = [part 0's variables, part 1's, ...]).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "lvtraj/mission/concepts/control_part.hpp"
#include "lvtraj/mission/steering_parts.hpp"  // the steering parts: polynomial_pitch_program, ..., phased_program
#include "lvtraj/optimize/concepts.hpp"
#include "lvtraj/simulate/initial_condition.hpp"
#include "lvtraj/vehicle/sequence.hpp"  // its coast_duration and final-burn overloads, found by qualified lookup below
#include "lvtraj/vehicle/vehicle.hpp"

namespace lvtraj::mission {

/// The payload mass [kg].
struct payload_variable {
  static constexpr control_kind kind = control_kind::vehicle;
  static constexpr int size = 1;
  double min = 0.0, max = 1e5;  ///< [kg]
  template <class V> [[nodiscard]] std::array<double, 1> lower(const V&) const { return {min}; }
  template <class V> [[nodiscard]] std::array<double, 1> upper(const V&) const { return {max}; }
  template <class V> [[nodiscard]] std::array<double, 1> scale(const V&) const { return {100.0}; }  // kg
  [[nodiscard]] static std::string_view name(int) noexcept { return "payload_kg"; }
  template <class V>
  void apply(const double* x, V& v) const { v.payload_mass = x[0]; }
};

/// The duration [s] of element I's coast (a coast element, or a restartable stage's coast).
template <std::size_t I>
struct coast_variable {
  static constexpr control_kind kind = control_kind::vehicle;
  static constexpr int size = 1;
  double min = 0.0, max = 2000.0;  ///< [s]
  template <class V> [[nodiscard]] std::array<double, 1> lower(const V&) const { return {min}; }
  template <class V> [[nodiscard]] std::array<double, 1> upper(const V&) const { return {max}; }
  template <class V> [[nodiscard]] std::array<double, 1> scale(const V&) const { return {100.0}; }  // s
  [[nodiscard]] static std::string_view name(int) noexcept { return "coast_s"; }
  template <class V>
  void apply(const double* x, V& v) const { vehicle::coast_duration(v.template element<I>()) = x[0]; }
};

/// The cut-off time [s] of element I's final burn (the fixed-payload objectives' free final burn time), between
/// `min_fraction` of the burn to depletion and depletion. The unburnt propellant is the margin.
template <std::size_t I>
struct final_burn_variable {
  static constexpr control_kind kind = control_kind::vehicle;
  static constexpr int size = 1;
  double min_fraction = 0.7;
  template <class V> [[nodiscard]] std::array<double, 1> lower(const V& v) const {
    return {min_fraction * vehicle::final_burn_time(v.template element<I>())};
  }
  template <class V> [[nodiscard]] std::array<double, 1> upper(const V& v) const {
    return {vehicle::final_burn_time(v.template element<I>())};
  }
  template <class V> [[nodiscard]] std::array<double, 1> scale(const V&) const { return {10.0}; }  // s
  [[nodiscard]] static std::string_view name(int) noexcept { return "final_burn_s"; }
  template <class V>
  void apply(const double* x, V& v) const { vehicle::set_final_burn_time(v.template element<I>(), x[0]); }
  /// [kg] the propellant left unburnt in the configured vehicle.
  template <class V>
  [[nodiscard]] static double margin(const V& v) { return v.template element<I>().unburnt_propellant(); }
};

/// The launch delay [s] after the nominal launch epoch (environment::greenwich_sidereal_angle): on a spherical,
/// uniformly rotating Earth it changes no flight, only turns the Earth (and so the orbit's RAAN) by omega_E * delay.
struct launch_delay_variable {
  static constexpr control_kind kind = control_kind::launch_delay;
  static constexpr int size = 1;
  double min = -43200.0, max = 43200.0;  ///< [s] half a day either way reaches every RAAN
  template <class V> [[nodiscard]] std::array<double, 1> lower(const V&) const { return {min}; }
  template <class V> [[nodiscard]] std::array<double, 1> upper(const V&) const { return {max}; }
  template <class V> [[nodiscard]] std::array<double, 1> scale(const V&) const { return {100.0}; }  // s
  [[nodiscard]] static std::string_view name(int) noexcept { return "launch_delay_s"; }
  [[nodiscard]] static double delay(const double* x) noexcept { return x[0]; }
};

/// A decision vector made of Parts, laid out in order; exactly one of them is a steering part. Models
/// mission::parameterisation_for<controls, Vehicle> for a Vehicle every part fits (control_part_for).
template <control_part... Parts>
  requires(((Parts::kind == control_kind::steering ? 1 : 0) + ... + 0) == 1)  // exactly one steering part
class controls {
  static constexpr std::array<int, sizeof...(Parts)> sizes{Parts::size...};
  static constexpr std::size_t steering_index = [] {
    constexpr std::array<bool, sizeof...(Parts)> is{(Parts::kind == control_kind::steering)...};
    std::size_t k = 0;
    while (!is[k]) ++k;
    return k;
  }();

 public:
  using part_types = std::tuple<Parts...>;
  static constexpr int num_variables = (Parts::size + ...);
  /// Where part k's slice starts in x.
  static constexpr std::array<int, sizeof...(Parts)> offsets = [] {
    std::array<int, sizeof...(Parts)> o{};
    for (std::size_t k = 1; k < o.size(); ++k) o[k] = o[k - 1] + sizes[k - 1];
    return o;
  }();
  using steering_part_type = std::tuple_element_t<steering_index, std::tuple<Parts...>>;
  using steering_type = typename steering_part_type::steering_type;
  using variables = optimize::vector<num_variables>;

  controls() = default;
  explicit controls(Parts... parts) : parts_(std::move(parts)...) {}

  template <class V> [[nodiscard]] variables lower(const V& v) const { return gather(v, [](const auto& p, const V& m) { return p.lower(m); }); }
  template <class V> [[nodiscard]] variables upper(const V& v) const { return gather(v, [](const auto& p, const V& m) { return p.upper(m); }); }
  template <class V> [[nodiscard]] variables scale(const V& v) const { return gather(v, [](const auto& p, const V& m) { return p.scale(m); }); }
  /// The name of variable k (with its unit).
  [[nodiscard]] std::string name(int k) const {
    std::string out;
    for_each_part([&](const auto& p, int offset) {
      if (k >= offset && k < offset + std::decay_t<decltype(p)>::size) out = p.name(k - offset);
    });
    return out;
  }
  /// The model vehicle with every vehicle part's variables written into it.
  template <class V>
  void apply(const variables& x, V& v) const {
    for_each_part([&](const auto& p, int offset) {
      if constexpr (std::decay_t<decltype(p)>::kind == control_kind::vehicle) p.apply(x.data() + offset, v);
    });
  }
  /// [s] the launch delay x sets (0 without a launch-delay part).
  [[nodiscard]] double launch_delay(const variables& x) const {
    double d = 0.0;
    for_each_part([&](const auto& p, int offset) {
      if constexpr (std::decay_t<decltype(p)>::kind == control_kind::launch_delay) d += p.delay(x.data() + offset);
    });
    return d;
  }
  template <class V>
  [[nodiscard]] steering_type law(const variables& x, const V& v, const std::optional<simulate::initial_condition>& start) const {
    return std::get<steering_index>(parts_).law(x.data() + offsets[steering_index], v, start);
  }
  /// The first part of type P, and where its slice starts.
  template <class P>
  [[nodiscard]] const P& part() const { return std::get<P>(parts_); }
  template <class P>
  [[nodiscard]] static constexpr int offset_of() {
    constexpr std::array<bool, sizeof...(Parts)> is{std::is_same_v<P, Parts>...};
    std::size_t k = 0;
    while (!is[k]) ++k;
    return offsets[k];
  }

 private:
  template <class F>
  void for_each_part(F&& f) const {
    [&]<std::size_t... K>(std::index_sequence<K...>) { (f(std::get<K>(parts_), offsets[K]), ...); }
    (std::index_sequence_for<Parts...>{});
  }
  template <class V, class Get>
  [[nodiscard]] variables gather(const V& v, Get&& get) const {
    variables out;
    for_each_part([&](const auto& p, int offset) {
      const auto a = get(p, v);
      for (std::size_t j = 0; j < a.size(); ++j) out[offset + static_cast<int>(j)] = a[j];
    });
    return out;
  }
  std::tuple<Parts...> parts_{};
};

static_assert(control_part<payload_variable> && control_part<coast_variable<0>> && control_part<final_burn_variable<0>>);
static_assert(control_part<launch_delay_variable>);

}  // namespace lvtraj::mission
