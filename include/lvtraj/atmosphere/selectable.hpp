#pragma once
/// \file An atmosphere chosen at run time among the library's models (US76, exponential, vacuum): the one
/// atmosphere type of every mission deck (deck/), so that a deck's choice needs no recompilation. One switch on
/// the model's index per evaluation, then the model's own `at`, inlined: no virtual call, no allocation.
#include <variant>

#include "lvtraj/atmosphere/exponential.hpp"
#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/atmosphere/vacuum.hpp"

namespace lvtraj::atmosphere {

class selectable {
 public:
  static constexpr bool has_kinks = true;  ///< US76's; none for the others
  selectable() = default;  // US76
  selectable(us76 a) : model_(a) {}          // NOLINT: implicit by design, any model converts
  selectable(exponential a) : model_(a) {}   // NOLINT
  selectable(vacuum a) : model_(a) {}        // NOLINT

  template <class Scalar>
  [[nodiscard]] state<Scalar> at(const Scalar& h) const {
    if (const auto* a = std::get_if<us76>(&model_)) return a->template at<Scalar>(h);
    if (const auto* a = std::get_if<exponential>(&model_)) return a->template at<Scalar>(h);
    return std::get_if<vacuum>(&model_)->template at<Scalar>(h);
  }
  /// The model's kink altitudes (us76::kinks), none for the smooth ones.
  [[nodiscard]] std::span<const double> kinks() const noexcept {
    if (const auto* a = std::get_if<us76>(&model_)) return a->kinks();
    return {};
  }
  /// The model in use: us76, exponential or vacuum.
  [[nodiscard]] const std::variant<us76, exponential, vacuum>& model() const noexcept { return model_; }

 private:
  std::variant<us76, exponential, vacuum> model_{};
};

static_assert(model<selectable>);

}  // namespace lvtraj::atmosphere
