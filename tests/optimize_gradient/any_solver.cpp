// The one compilation of the tests' solver, gradient_projection on any_problem (declared in test_support.hpp).
#include "test_support.hpp"

LVTRAJ_TEST_ANY_SOLVER(template);
