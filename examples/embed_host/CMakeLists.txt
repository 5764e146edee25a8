# A game-style host with its own Bullet world, built against an installed towsim:
#   cmake -S examples/embed_host -B build-host -DCMAKE_PREFIX_PATH=/where/towsim/is/installed
# or with pkg-config alone:
#   g++ -std=c++20 -O2 main.cc $(pkg-config --cflags --libs towsim)
cmake_minimum_required(VERSION 3.25)
project(towsim_embed_host LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(towsim 0.1 REQUIRED)
add_executable(embed_host main.cc)
# towsim::engine brings Bullet with towsim's precision, Eigen and towsim::hydro: nothing else.
target_link_libraries(embed_host PRIVATE towsim::engine)
