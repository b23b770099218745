# A contact law out of the tree: Hertz normal force, tangential spring with a
# Coulomb cap, viscous normal damping (hertz_mindlin.cpp). Copy this directory
# to start your own law.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<where gouge is installed>   # Release unless told otherwise
#   cmake --build build
#   GOUGE_PLUGIN_PATH=$PWD/build gouge run scene.yaml
cmake_minimum_required(VERSION 3.22)
project(gouge_hertz_mindlin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(gouge 0.1 REQUIRED)   # gouge::gouge_core, the headers gouge/contact/, gouge_add_plugin()

gouge_add_plugin(hertz_mindlin SOURCES hertz_mindlin.cpp)
