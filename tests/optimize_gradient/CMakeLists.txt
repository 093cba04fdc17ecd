lvtraj_add_test(test_optimize_gradient gradient_projection_test.cpp inequality_test.cpp any_solver.cpp)
# Three translation units (no unity build): any_solver.cpp compiles the solver the tests share (gradient_projection
# on any_problem) and the test files only declare it (extern template, test_support.hpp), which one unity unit could
# not do; the test files' fixed-size solves are each file's own.
set_target_properties(test_optimize_gradient PROPERTIES UNITY_BUILD OFF)
