# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(nscd VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O3 without -march=native: results must not depend on the build machine
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(NSCD_BUILD_TESTS "Build the GoogleTest unit tests" ON)
option(NSCD_BUILD_BENCH "Build the benchmark executables (not run by ctest)" ON)
set(NSCD_SANITIZE "" CACHE STRING "Sanitizers, e.g. \"address;undefined\"")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)

if(NSCD_SANITIZE)
  string(REPLACE ";" "," _nscd_sanitizers "${NSCD_SANITIZE}")
  add_compile_options(-fsanitize=${_nscd_sanitizers} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_nscd_sanitizers})
endif()

# Every src/*.cpp goes into the library. The neighbour-search sources are the
# only ones that see CGAL (and its -frounding-math): an object library keeps
# those flags away from the rest of the engine.
file(GLOB NSCD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB NSCD_CGAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/NeighbourSearch*.cpp)
if(NSCD_CGAL_SOURCES)
  list(REMOVE_ITEM NSCD_SOURCES ${NSCD_CGAL_SOURCES})
endif()

add_library(nscd SHARED ${NSCD_SOURCES})
target_include_directories(nscd PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(nscd PUBLIC Eigen3::Eigen)
target_compile_options(nscd PRIVATE -Wall -Wextra)

if(NSCD_CGAL_SOURCES)
  add_library(nscd_cgal OBJECT ${NSCD_CGAL_SOURCES})
  target_include_directories(nscd_cgal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(nscd_cgal PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)
  target_sources(nscd PRIVATE $<TARGET_OBJECTS:nscd_cgal>)
  target_link_libraries(nscd PRIVATE CGAL::CGAL)  # CGAL's link dependencies (gmp, mpfr)
endif()

include(GNUInstallDirs)
install(TARGETS nscd
  LIBRARY DESTINATION lib
  ARCHIVE DESTINATION lib
  RUNTIME DESTINATION bin)
install(DIRECTORY include/nscd DESTINATION include)

if(NSCD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB NSCD_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test*.cpp)
  foreach(test_source ${NSCD_TESTS})
    get_filename_component(test_name ${test_source} NAME_WE)
    add_executable(${test_name} ${test_source})
    target_link_libraries(${test_name} PRIVATE nscd GTest::gtest GTest::gtest_main)
    target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    target_compile_definitions(${test_name} PRIVATE NSCD_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
    gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60)
  endforeach()
endif()

if(NSCD_BUILD_BENCH)
  file(GLOB NSCD_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(bench_source ${NSCD_BENCHES})
    get_filename_component(bench_name ${bench_source} NAME_WE)
    add_executable(${bench_name} ${bench_source})
    target_link_libraries(${bench_name} PRIVATE nscd)
  endforeach()
endif()
