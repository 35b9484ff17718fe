# spheroid: parallel-plate compression of multicellular spheroids.
#
# One library (libspheroid) holds all the code; the executable `spheroid`
# and every test link against it, so each heavy deal.II translation unit is
# compiled once.
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED
  HINTS ${deal.II_DIR} ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

project(spheroid VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

foreach(_feature P4EST TRILINOS MPI)
  if(NOT DEAL_II_WITH_${_feature})
    message(FATAL_ERROR "spheroid needs deal.II configured with ${_feature}.")
  endif()
endforeach()

# The optimiser of the fits (source/fit/least_squares.cc).
find_package(Ceres REQUIRED)
# MUMPS, called directly for symmetric matrices (source/core/mumps_solver.cc);
# deal.II's Trilinos already depends on it.
find_library(MUMPS_LIBRARY dmumps REQUIRED)
find_path(MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

file(GLOB_RECURSE SPHEROID_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/source/*.cc)
add_library(spheroid_lib SHARED ${SPHEROID_SOURCES})
target_include_directories(spheroid_lib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# The version and git commit, refreshed at every build (source/core/version.cc).
set(SPHEROID_VERSION_INFO ${CMAKE_BINARY_DIR}/generated/spheroid_version_info.h)
add_custom_target(spheroid_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DOUTPUT=${SPHEROID_VERSION_INFO} -DVERSION=${PROJECT_VERSION}
    -P ${CMAKE_SOURCE_DIR}/cmake/write_version_info.cmake
  BYPRODUCTS ${SPHEROID_VERSION_INFO}
  COMMENT "Recording the version and git commit")
add_dependencies(spheroid_lib spheroid_version_info)
target_include_directories(spheroid_lib PRIVATE ${CMAKE_BINARY_DIR}/generated)
set_target_properties(spheroid_lib PROPERTIES OUTPUT_NAME spheroid)
deal_ii_setup_target(spheroid_lib)
# Ceres and MUMPS are private: no header of the library includes them, so a downstream
# code needs neither its headers nor its package.  (deal_ii_setup_target
# uses the plain signature of target_link_libraries, which admits no
# PRIVATE; the LINK_LIBRARIES property is what PRIVATE sets.)
set_property(TARGET spheroid_lib APPEND PROPERTY LINK_LIBRARIES Ceres::ceres
  ${MUMPS_LIBRARY})
target_include_directories(spheroid_lib PRIVATE ${MUMPS_INCLUDE_DIR})

add_executable(spheroid app/spheroid.cc)
target_link_libraries(spheroid spheroid_lib)
deal_ii_setup_target(spheroid)

# cmake --install: the executable, the library with its headers, and a
# package configuration for find_package(spheroid) (cmake/spheroidConfig.cmake.in).
install(TARGETS spheroid spheroid_lib EXPORT spheroidTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/spheroid
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(SPHEROID_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/spheroid)
install(EXPORT spheroidTargets NAMESPACE spheroid::
  DESTINATION ${SPHEROID_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/spheroidConfig.cmake.in
  ${CMAKE_BINARY_DIR}/spheroidConfig.cmake
  INSTALL_DESTINATION ${SPHEROID_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/spheroidConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/spheroidConfig.cmake
  ${CMAKE_BINARY_DIR}/spheroidConfigVersion.cmake
  DESTINATION ${SPHEROID_CMAKE_DIR})
# The executable finds the library where it is installed.
set_target_properties(spheroid PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_custom_target(indent
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/indent.sh
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Formatting all C++ files with clang-format")

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
