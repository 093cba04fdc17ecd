// The design promises "no heap allocation inside a flight without dense output" (docs/development.md, "Design";
// simulate/fly.hpp). This executable replaces the global operator new/delete with counting versions and checks
// that a VLS-1 flight (every formulation) and one evaluate() of the direct method's problem allocate nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>

#include <lvtraj/dynamics/cartesian.hpp>
#include <lvtraj/dynamics/inertial_orbit_plane.hpp>
#include <lvtraj/dynamics/planet_fixed.hpp>
#include <lvtraj/mission/max_payload.hpp>
#include <lvtraj/simulate/fly.hpp>
#include <lvtraj/vehicles/vls1.hpp>

#include "counter.hpp"

std::atomic<long long> lvtraj_test::allocations{0};

namespace {
using lvtraj_test::allocations;

void* counted_alloc(std::size_t n) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
void* counted_aligned_alloc(std::size_t n, std::align_val_t al) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = std::max(static_cast<std::size_t>(al), sizeof(void*));
  void* p = nullptr;
  if (posix_memalign(&p, a, n == 0 ? 1 : n) != 0) return nullptr;
  return p;
}
}  // namespace

// ---- the replaceable global allocation functions ([new.delete]) ----
void* operator new(std::size_t n) {
  if (void* p = counted_alloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = counted_alloc(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_alloc(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_alloc(n); }
void* operator new(std::size_t n, std::align_val_t al) {
  if (void* p = counted_aligned_alloc(n, al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t al) {
  if (void* p = counted_aligned_alloc(n, al)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return counted_aligned_alloc(n, al);
}
void* operator new[](std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return counted_aligned_alloc(n, al);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;

using lvtraj_test::allocations_in;

TEST(Allocation, TheCounterCountsNew) {
  const long long n = allocations_in([] {
    auto* p = new double(1.0);
    asm volatile("" : : "g"(p) : "memory");  // keep the compiler from eliding the pair
    delete p;
    auto v = std::make_unique<int[]>(16);
    asm volatile("" : : "g"(v.get()) : "memory");
  });
  EXPECT_EQ(n, 2);
}

template <class F>
class FlightAllocation : public ::testing::Test {};
using formulations = ::testing::Types<dynamics::cartesian, dynamics::inertial_orbit_plane, dynamics::planet_fixed>;
TYPED_TEST_SUITE(FlightAllocation, formulations);

TYPED_TEST(FlightAllocation, FlyWithoutDenseOutputAllocatesNothing) {
  const auto vehicle = vls1::make();
  const auto env = vls1::environment();
  const auto pitch = vls1::paper_pitch();
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = 1e-9;
  std::size_t steps = 0;
  const auto fly = [&] {
    const auto res = simulate::fly<TypeParam>(vehicle, env, pitch, o);
    ASSERT_TRUE(res.ok());
    steps = res.steps;
  };
  const long long first = allocations_in(fly);   // set-up: anything the first call in the process needs
  const long long second = allocations_in(fly);  // a flight
  // a whole flight was counted: 96-110 steps at rtol 1e-9 (102-118 under odeint's step control)
  EXPECT_GT(steps, 90u);
  EXPECT_EQ(second, 0) << "a second VLS-1 flight without dense output allocated " << second << " times";
  EXPECT_EQ(first, 0) << "even the first flight in the process should allocate nothing (got " << first << ")";
}

TYPED_TEST(FlightAllocation, PathPeaksAndAHeatFluxFairingAllocateNothing) {
  auto vehicle = vls1::make();
  vehicle.payload_fairing = {150.0, 0.0, 1135.0};  // jettisoned on the heat flux (simulate/path.hpp)
  const auto env = vls1::environment();
  const auto pitch = vls1::paper_pitch();
  simulate::options o;
  o.track_path_peaks = true;
  const auto fly = [&] {
    const auto res = simulate::fly<TypeParam>(vehicle, env, pitch, o);
    ASSERT_TRUE(res.ok());
    ASSERT_TRUE(res.peaks.has_value());
  };
  (void)allocations_in(fly);  // set-up of the first call, counted in the test above
  const long long n = allocations_in(fly);
  EXPECT_EQ(n, 0) << "a flight with path peaks and a heat-flux fairing allocated " << n << " times";
}

TYPED_TEST(FlightAllocation, DenseOutputReservesItsSamplesOnce) {
  const auto vehicle = vls1::make();
  const auto env = vls1::environment();
  const auto pitch = vls1::paper_pitch();
  simulate::options o;
  o.sample_interval = 1.0;
  std::size_t samples = 0;
  const long long n = allocations_in([&] {
    const auto res = simulate::fly<TypeParam>(vehicle, env, pitch, o);
    ASSERT_TRUE(res.ok());
    samples = res.samples.size();
  });
  EXPECT_GT(samples, 600u);
  EXPECT_EQ(n, 1) << "simulate/sampler.hpp: 'the sample vector is reserved once, up front'";
}

TEST(Allocation, MaxPayloadEvaluateAllocatesNothing) {
  using problem =
      mission::max_payload_problem<dynamics::inertial_orbit_plane, vls1::type, atmosphere::us76, vls1::coast_index>;
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = 1e-10;
  const problem p(vls1::make(), vls1::environment(), {500e3}, vls1::vertical_rise, o);
  problem::variables x;
  x << vls1::paper_payload, vls1::paper_coast, 72.57 * units::deg, 31.47 * units::deg, -0.08 * units::deg;
  double f = 0.0;
  problem::constraints c;
  bool ok = false;
  const auto evaluate = [&] { ok = p.evaluate(x, f, c); };
  (void)allocations_in(evaluate);
  const long long n = allocations_in(evaluate);
  EXPECT_TRUE(ok);
  EXPECT_DOUBLE_EQ(f, -vls1::paper_payload);
  EXPECT_EQ(n, 0) << "max_payload_problem::evaluate allocated " << n << " times";
}

TEST(Allocation, MaxPayloadEvaluateAllocatesNothingInThe2ndFormulation) {
  using problem = mission::max_payload_problem<dynamics::planet_fixed, vls1::type, atmosphere::us76, vls1::coast_index>;
  const problem p(vls1::make(), vls1::environment(), {500e3}, vls1::vertical_rise);
  problem::variables x;
  x << 250.0, 330.0, 74.0 * units::deg, 36.0 * units::deg, 50.0 * units::deg;
  double f = 0.0;
  problem::constraints c;
  bool ok = false;
  const auto evaluate = [&] { ok = p.evaluate(x, f, c); };
  (void)allocations_in(evaluate);
  EXPECT_EQ(allocations_in(evaluate), 0);
  EXPECT_TRUE(ok);
}

}  // namespace
