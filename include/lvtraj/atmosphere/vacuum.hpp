#pragma once
/// \file No atmosphere: zero density and pressure everywhere (vacuum arcs, tests of the vacuum equations).
#include "lvtraj/atmosphere/concepts.hpp"

namespace lvtraj::atmosphere {

struct vacuum {
  static constexpr bool has_kinks = false;
  template <class Scalar>
  [[nodiscard]] state<Scalar> at(const Scalar& /*h*/) const {
    // The speed of sound is a formal 1 m/s so that a Mach number stays finite; nothing depends on it here.
    return {Scalar(0), Scalar(0), Scalar(0), Scalar(1)};
  }
};

static_assert(model<vacuum>);

}  // namespace lvtraj::atmosphere
