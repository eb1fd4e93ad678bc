# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmark programs of benchmarks/siconosNlgs (see README.md). libnscd is found in the
# install prefix given by NSCD_LIBNSCD (cache variable, default: the environment variable
# set by etc/bashrc), i.e. <prefix>/include/nscd and <prefix>/lib/libnscd.so.
cmake_minimum_required(VERSION 3.16)
project(siconosNlgs LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")  # as libnscd itself: no -march=native

set(NSCD_LIBNSCD "$ENV{NSCD_LIBNSCD}" CACHE PATH "libnscd install prefix")
if(NOT NSCD_LIBNSCD)
  message(FATAL_ERROR "NSCD_LIBNSCD is not set: source etc/bashrc or pass -DNSCD_LIBNSCD=<prefix>")
endif()
# Found anew at every configure: cached results would keep the headers and library of
# the prefix a build directory was first configured with when NSCD_LIBNSCD changes.
unset(NSCD_INCLUDE_DIR CACHE)
unset(NSCD_LIBRARY CACHE)
find_path(NSCD_INCLUDE_DIR nscd/System.hpp PATHS "${NSCD_LIBNSCD}/include" NO_DEFAULT_PATH REQUIRED)
find_library(NSCD_LIBRARY nscd PATHS "${NSCD_LIBNSCD}/lib" NO_DEFAULT_PATH REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(nscd::nscd SHARED IMPORTED)
set_target_properties(nscd::nscd PROPERTIES
  IMPORTED_LOCATION "${NSCD_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${NSCD_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES Eigen3::Eigen)

foreach(program makePacking nlgsFc3d)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE nscd::nscd)
  target_compile_options(${program} PRIVATE -Wall -Wextra)
  # run against the very libnscd found above, whatever LD_LIBRARY_PATH says (DT_RPATH, not
  # DT_RUNPATH: the latter would let etc/bashrc's LD_LIBRARY_PATH win)
  set_target_properties(${program} PROPERTIES BUILD_RPATH "${NSCD_LIBNSCD}/lib")
  target_link_options(${program} PRIVATE -Wl,--disable-new-dtags)
endforeach()
