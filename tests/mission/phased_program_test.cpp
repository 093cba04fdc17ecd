// mission::phased_program: two steering parts chained over the sub-phases, here the paper's polynomial
// pitch (Eq. 24) from lift-off and the linear tangent law (Bryson & Ho 1975, sec. 2.7) from VLS-1's 4th-stage
// ignition. Its layout, names, bounds and scales are its parts' in order; its law is control::by_phase switching at
// the named sub-phase, whose polynomial pitch ends (t_bf) where the linear tangent starts, moving with the coast.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <span>
#include <string>

#include "lvtraj/control/linear_tangent.hpp"
#include "lvtraj/mission/controls.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using units::deg;

using tangent_maker = control::linear_tangent (*)(std::span<const double>);
using tangent_program = mission::law_program<control::linear_tangent, tangent_maker>;
using phased = mission::phased_program<mission::polynomial_pitch_program, tangent_program>;

// VLS-1's sub-phases: stage 1, 2, 3, the coast, stage 4 (one each)
constexpr std::size_t stage4_ignition = 4;

phased make_phased(std::size_t from = stage4_ignition) {
  const mission::polynomial_pitch_program pitch{vls1::vertical_rise, mission::pitch_knot::first_burnout, {0.0, 0.0, -1.0},
                                                {3.0, 1.5, 1.0}};
  const tangent_program tangent{&control::linear_tangent::from_parameters, {-60.0, -0.1, 0.0, 0.0}, {60.0, 0.1, 0.0, 0.0},
                                {10.0, 1e-3, 1.0, 1.0}};
  return {pitch, tangent, from};
}

// x = [beta1..3 (rad), pitch0 (deg), c (1/s), yaw0, yaw rate]
constexpr std::array<double, 7> x{72.57 * deg, 31.47 * deg, -0.08 * deg, 20.0, 0.002, 0.0, 0.0};

TEST(PhasedProgram, LaysOutItsPartsInOrder) {
  const auto p = make_phased();
  const auto v = vls1::make();
  static_assert(phased::size == 3 + 4);
  EXPECT_EQ(p.first.phases, stage4_ignition);  // the pitch is told where its segment ends
  const std::array<std::string, 7> names{"beta1_rad", "beta2_rad", "beta3_rad", "pitch0_deg", "tan_pitch_rate_per_s", "yaw0_deg",
                                         "yaw_rate_deg_per_s"};
  for (int k = 0; k < phased::size; ++k) EXPECT_EQ(p.name(k), names[static_cast<std::size_t>(k)]) << k;
  const std::array<double, 7> lower{0.0, 0.0, -1.0, -60.0, -0.1, 0.0, 0.0}, upper{3.0, 1.5, 1.0, 60.0, 0.1, 0.0, 0.0},
      scale{0.1, 0.1, 0.1, 10.0, 1e-3, 1.0, 1.0};
  EXPECT_EQ(p.lower(v), lower);
  EXPECT_EQ(p.upper(v), upper);  // the yaw held in-plane: min = max = 0
  EXPECT_EQ(p.scale(v), scale);
  // in a decision vector: [payload, coast, the pitch's three, the tangent's four]
  using C = mission::controls<mission::payload_variable, mission::coast_variable<vls1::coast_index>, phased>;
  static_assert(C::num_variables == 9 && C::offset_of<phased>() == 2);
  const C c({}, {}, p);
  EXPECT_EQ(c.name(2), "beta1_rad");
  EXPECT_EQ(c.name(5), "pitch0_deg");
  EXPECT_EQ(c.name(8), "yaw_rate_deg_per_s");
}

TEST(PhasedProgram, SwitchesToTheLinearTangentAtTheNamedSubPhase) {
  const auto v = vls1::make();
  const auto law = make_phased().law(x.data(), v, std::nullopt);
  EXPECT_EQ(law.first, (std::array<std::size_t, 2>{0, stage4_ignition}));
  for (std::size_t k = 0; k < stage4_ignition; ++k) EXPECT_EQ(law.segment_of(k), 0u) << k;
  EXPECT_EQ(law.segment_of(stage4_ignition), 1u);
  // The pitch's t_b1 at the first burnout, its t_bf at the 4th-stage ignition (the coast's end), not at injection.
  const auto& pitch = std::get<0>(law.laws);
  const double ignition = vls1::stage1.burn_time + vls1::stage2.burn_time + vls1::stage3.burn_time + vls1::paper_coast;
  EXPECT_DOUBLE_EQ(pitch.t_b1, vls1::stage1.burn_time);
  EXPECT_DOUBLE_EQ(pitch.t_bf, ignition);
  EXPECT_DOUBLE_EQ(pitch.beta1, x[0]);
  const auto& tangent = std::get<1>(law.laws);
  EXPECT_DOUBLE_EQ(tangent.pitch0, 20.0 * deg);
  EXPECT_EQ(tangent.tan_rate, 0.002);
  // The angles: the polynomial's in the 3rd stage, the linear tangent's on its own clock in the 4th.
  control::steering_context<double> c{};
  const std::array<double, 1> clock{ignition};  // by_phase's one extra state: the segment's start
  c.t = 150.0;
  c.phase = 2;
  EXPECT_EQ(law.angles(c, clock.data()).pitch, pitch.pitch_at(150.0));
  c.t = ignition + 30.0;
  c.phase = stage4_ignition;
  EXPECT_DOUBLE_EQ(law.angles(c, clock.data()).pitch, std::atan(std::tan(20.0 * deg) - 0.002 * 30.0));  // Bryson & Ho 2.7
  EXPECT_EQ(law.angles(c, clock.data()).yaw, 0.0);
}

TEST(PhasedProgram, ThePitchEndMovesWithTheCoast) {
  const auto p = make_phased();
  auto v = vls1::make();
  const double before = std::get<0>(p.law(x.data(), v, std::nullopt).laws).t_bf;
  mission::coast_variable<vls1::coast_index>{}.apply(std::array<double, 1>{vls1::paper_coast + 25.0}.data(), v);
  EXPECT_DOUBLE_EQ(std::get<0>(p.law(x.data(), v, std::nullopt).laws).t_bf, before + 25.0);
  // alone, the program ends at the last burnout instead (the paper's direct method: 74.546 s later)
  const mission::polynomial_pitch_program alone{vls1::vertical_rise};
  EXPECT_DOUBLE_EQ(alone.law(x.data(), v, std::nullopt).t_bf, before + 25.0 + vls1::stage4.burn_time);
}

TEST(PhasedProgram, RefusesASecondLawFromLiftOff) {
  EXPECT_THROW((void)make_phased(0), invalid_input);
}

}  // namespace
