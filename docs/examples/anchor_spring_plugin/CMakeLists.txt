# An out-of-tree gouge plugin: copy this directory to start your own.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<where gouge is installed>
#   cmake --build build
#   GOUGE_PLUGIN_PATH=$PWD/build gouge run scene.yaml
cmake_minimum_required(VERSION 3.22)
project(gouge_anchor_spring LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(gouge 0.1 REQUIRED)   # imports gouge::gouge_core and gouge_add_plugin()

gouge_add_plugin(anchor_spring SOURCES anchor_spring.cpp)
