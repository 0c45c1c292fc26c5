# A C++ controller's build against an installed paradyn:
#   cmake --install build/core --prefix /opt/paradyn     (after building core/)
#   cmake -S examples/cpp -B build/example -DCMAKE_PREFIX_PATH=/opt/paradyn
#   cmake --build build/example && build/example/feed_forward
cmake_minimum_required(VERSION 3.18)
project(paradyn_feed_forward LANGUAGES CXX)

find_package(paradyn REQUIRED)

add_executable(feed_forward feed_forward.cpp)
target_link_libraries(feed_forward PRIVATE paradyn::paradyn)
