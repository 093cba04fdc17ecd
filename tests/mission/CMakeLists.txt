# direct_test and objectives_test fly the same VLS-1 direct problem: one unity translation unit compiles it once.
lvtraj_add_test(test_mission_direct direct_test.cpp objectives_test.cpp)
# The two hybrid suites run the hybrid method on the same two vehicles: its instantiations (the swarm, both modes'
# flights and dual-number replays, the polishes) and the direct solves before it are compiled once, in a library of
# their own (direct_then_hybrid.hpp).
add_library(lvtraj_test_hybrid STATIC direct_then_hybrid.cpp)
target_link_libraries(lvtraj_test_hybrid PUBLIC lvtraj::lvtraj)
find_package(Threads REQUIRED)
lvtraj_add_test(test_mission_hybrid hybrid_test.cpp)
target_link_libraries(test_mission_hybrid PRIVATE lvtraj_test_hybrid Threads::Threads)
lvtraj_add_test(test_mission_hybrid_seeds hybrid_seeds_test.cpp)
target_link_libraries(test_mission_hybrid_seeds PRIVATE lvtraj_test_hybrid Threads::Threads)
lvtraj_add_test(test_mission_gto gto_test.cpp)
lvtraj_add_test(test_mission_linear_tangent linear_tangent_test.cpp)
lvtraj_add_test(test_mission_phased phased_program_test.cpp)
lvtraj_add_test(test_mission_inclination inclination_test.cpp)
lvtraj_add_test(test_mission_path path_constraints_test.cpp)
lvtraj_add_test(test_mission_targets targets_test.cpp)
lvtraj_add_test(test_mission_sensitivity sensitivity_test.cpp)
# The hybrid method's problems (resumed start, the costate-free law's states): their own translation unit.
lvtraj_add_test(test_mission_hybrid_sensitivity hybrid_sensitivity_test.cpp)
# The conformance suites of the mission concepts (targets, objectives, start policies, control parts): no flight.
lvtraj_add_test(test_mission_conformance conformance_test.cpp)
