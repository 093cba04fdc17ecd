# lvtraj, the flat hand-written baseline and the object-oriented baseline compute the same thing
# (benchmarks/baselines/*.hpp; header-only, no Google Benchmark needed).
lvtraj_add_test(test_baselines baselines_test.cpp)
target_include_directories(test_baselines PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks)
