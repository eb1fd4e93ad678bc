# SPDX-License-Identifier: GPL-3.0-or-later
# Driver of the dry-deposition benchmark. libnscd comes from an install prefix:
#   cmake -S . -B build -DNSCD_LIBNSCD=/path/to/prefix     (default: $ENV{NSCD_LIBNSCD})
# with the headers in <prefix>/include and the library in <prefix>/lib/libnscd.so.
cmake_minimum_required(VERSION 3.16)
project(nscdDryDeposit LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")  # like libnscd itself: no -march=native

set(NSCD_LIBNSCD "$ENV{NSCD_LIBNSCD}" CACHE PATH "libnscd install prefix")
if(NOT NSCD_LIBNSCD)
  message(FATAL_ERROR "Set NSCD_LIBNSCD (source /work/main/etc/bashrc or pass -DNSCD_LIBNSCD=prefix)")
endif()
# Found anew at every configure: cached results would keep the headers and library of
# the prefix a build directory was first configured with when NSCD_LIBNSCD changes.
unset(NSCD_INCLUDE_DIR CACHE)
unset(NSCD_LIBRARY CACHE)
find_path(NSCD_INCLUDE_DIR nscd/System.hpp PATHS "${NSCD_LIBNSCD}/include" NO_DEFAULT_PATH)
find_library(NSCD_LIBRARY nscd PATHS "${NSCD_LIBNSCD}/lib" NO_DEFAULT_PATH)
if(NOT NSCD_INCLUDE_DIR OR NOT NSCD_LIBRARY)
  message(FATAL_ERROR "libnscd not found under ${NSCD_LIBNSCD} (include/nscd/System.hpp, lib/libnscd.so)")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# heapCounter.cpp takes the place of malloc & co. for the whole process (the heap column)
add_executable(deposit deposit.cpp heapCounter.cpp)
target_include_directories(deposit PRIVATE "${NSCD_INCLUDE_DIR}")
target_link_libraries(deposit PRIVATE "${NSCD_LIBRARY}" Eigen3::Eigen)
set_target_properties(deposit PROPERTIES BUILD_RPATH "${NSCD_LIBNSCD}/lib")
target_compile_options(deposit PRIVATE -Wall -Wextra)

# updateCost: the cost of one contact update in small and large dumped problems
add_executable(updateCost updateCost.cpp)
target_include_directories(updateCost PRIVATE "${NSCD_INCLUDE_DIR}")
target_link_libraries(updateCost PRIVATE "${NSCD_LIBRARY}" Eigen3::Eigen)
set_target_properties(updateCost PROPERTIES BUILD_RPATH "${NSCD_LIBNSCD}/lib")
target_compile_options(updateCost PRIVATE -Wall -Wextra)

# subproblem: a dumped problem solved whole and in windows with prescribed boundaries
add_executable(subproblem subproblem.cpp)
target_include_directories(subproblem PRIVATE "${NSCD_INCLUDE_DIR}")
target_link_libraries(subproblem PRIVATE "${NSCD_LIBRARY}" Eigen3::Eigen)
set_target_properties(subproblem PROPERTIES BUILD_RPATH "${NSCD_LIBNSCD}/lib")
target_compile_options(subproblem PRIVATE -Wall -Wextra)
