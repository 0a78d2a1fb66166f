# A lab's plugin with two Points3D input ports, built out of tree against an installed
# kinelab SDK by tests/host/out_of_tree_ports_test.sh:
#   cmake -S . -B build -G Ninja -DCMAKE_PREFIX_PATH=<kinelab prefix>
#   cmake --build build
# It links the SDK core only (kinelab::sdk, through kinelab_add_plugin).
cmake_minimum_required(VERSION 3.25)
project(two_trials_plugin LANGUAGES CXX)

find_package(kinelab REQUIRED)

kinelab_add_plugin(two_trials
  SOURCES two_trials.cpp
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
