// The time step allocates no memory: every buffer is sized before the loop.
#include "wcbsmpm/case_config.hpp"
#include "wcbsmpm/setup.hpp"
#include "wcbsmpm/stepper.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> allocations{0};
}

// Count every allocation of the test process.
void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  ++allocations;
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
// GCC (-Wmismatched-new-delete) cannot see that these operator new call malloc, and warns on free().
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

template <int Dim, int Order>
long allocations_in_steps(const std::string& case_file, int n_steps) {
  const auto config = wcbsmpm::load_case(std::string(WCBSMPM_CASES_DIR) + "/" + case_file,
                                         {"basis.order=" + std::to_string(Order), "domain.cell=0.04"});
  const auto fluid = wcbsmpm::make_fluid(config);
  auto grid = wcbsmpm::make_grid<Dim>(config);
  auto particles = wcbsmpm::make_particles<Dim>(config, grid, fluid.eos);
  wcbsmpm::Stepper<Dim, Order> stepper(std::move(grid), std::move(particles), fluid,
                                       wcbsmpm::make_vector<Dim>(config.gravity_m_per_s2), wcbsmpm::make_gate(config),
                                       config.relative_mass_threshold);
  stepper.step(1e-5);  // warm-up: the thread pool and the schedule's buffers
  const long before = allocations.load();
  for (int k = 0; k < n_steps; ++k) stepper.step(1e-5);
  return allocations.load() - before;
}

TEST(StepLoop, AllocatesNothingIn2D) {
  EXPECT_EQ((allocations_in_steps<2, 1>("dambreak_lobovsky_h300.toml", 50)), 0);
  EXPECT_EQ((allocations_in_steps<2, 2>("dambreak_lobovsky_h300.toml", 50)), 0);
  EXPECT_EQ((allocations_in_steps<2, 3>("dambreak_lobovsky_h300.toml", 50)), 0);
}

TEST(StepLoop, AllocatesNothingIn3D) {
  EXPECT_EQ((allocations_in_steps<3, 2>("dambreak_lobovsky_h300_3d.toml", 20)), 0);
}

}  // namespace
