cmake_minimum_required(VERSION 3.25)
project(lvtraj VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only launch-vehicle ascent trajectory optimisation")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)   # odeint and hana are header-only
find_package(Threads REQUIRED)      # the optimisers' finite differences and swarms run on std::thread

add_library(lvtraj INTERFACE)
add_library(lvtraj::lvtraj ALIAS lvtraj)
target_compile_features(lvtraj INTERFACE cxx_std_20)
target_include_directories(lvtraj INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lvtraj INTERFACE Eigen3::Eigen Boost::headers Threads::Threads)

install(TARGETS lvtraj EXPORT lvtrajTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT lvtrajTargets NAMESPACE lvtraj:: DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/lvtraj)
configure_package_config_file(cmake/lvtrajConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/lvtrajConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/lvtraj)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lvtrajConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lvtrajConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/lvtrajConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/lvtraj)

if(PROJECT_IS_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  option(LVTRAJ_BUILD_TESTS "Build the GoogleTest suites" ON)
  option(LVTRAJ_BUILD_EXAMPLES "Build the examples" ON)
  option(LVTRAJ_BUILD_APPS "Build the lvtraj command" ON)
  option(LVTRAJ_BUILD_BENCHMARKS "Build the Google Benchmark suites" OFF)
  # ON: AddressSanitizer + UndefinedBehaviorSanitizer, with float-cast-overflow (a double-to-integer cast out of
  # range), which GCC's "undefined" group leaves out. thread: ThreadSanitizer (scripts/test.sh builds and runs only
  # the multi-threaded optimisation tests with it).
  set(LVTRAJ_SANITIZE OFF CACHE STRING "Sanitizers for the tests: OFF, ON (address + undefined) or thread")
  set_property(CACHE LVTRAJ_SANITIZE PROPERTY STRINGS OFF ON thread)
  if(LVTRAJ_SANITIZE STREQUAL "thread")
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
  elseif(LVTRAJ_SANITIZE)
    # UBSan's null and alignment checks are left out: on the AutoDiff flights (tests/mission/sensitivity_test.cpp) they
    # multiplied the compile time by more than ten (UBSan alone at -O2: over 600 s with them, 54 s without; 62 s
    # plain at -O3; GCC 12), and ASan already reports a null or wild dereference. -O2 instead of Release's -O3: with
    # ASan and the remaining checks that translation unit compiles in 317 s at -O2, in over 600 s at -O1, and did not
    # finish in 20 min at -O3 with every check.
    add_compile_options(-O2 -fsanitize=address,undefined,float-cast-overflow -fno-sanitize=null,alignment
                        -fno-omit-frame-pointer -fno-sanitize-recover=undefined,float-cast-overflow)
    add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  endif()
  add_compile_options(-Wall -Wextra -Wpedantic)
  if(LVTRAJ_BUILD_APPS OR LVTRAJ_BUILD_EXAMPLES)
    add_subdirectory(apps)  # the programs' support libraries, and the lvtraj command with LVTRAJ_BUILD_APPS
  endif()
  if(LVTRAJ_BUILD_EXAMPLES)
    add_subdirectory(examples)
  endif()
  if(LVTRAJ_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  if(LVTRAJ_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
  endif()
endif()
