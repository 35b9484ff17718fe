# A downstream code of the installed spheroid library (tests/install).
cmake_minimum_required(VERSION 3.13.4)
find_package(spheroid REQUIRED)
find_package(deal.II 9.4 REQUIRED)
deal_ii_initialize_cached_variables()
project(downstream LANGUAGES CXX)
add_executable(downstream downstream.cc)
target_link_libraries(downstream spheroid::spheroid_lib)
deal_ii_setup_target(downstream)
