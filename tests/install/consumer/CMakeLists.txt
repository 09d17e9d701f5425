# A project of its own that uses an installed raisc through find_package.
cmake_minimum_required(VERSION 3.20)
project(raisc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(raisc REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE raisc::raisc_core)
