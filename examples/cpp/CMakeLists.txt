# A program of a user's own built against an installed flexarm:
#   cmake -S examples/cpp -B build/example -DCMAKE_PREFIX_PATH=P && cmake --build build/example
#   build/example/arm_example P/share/flexarm/scenarios/semicircle_flexible.yaml
cmake_minimum_required(VERSION 3.25)
project(flexarm_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(flexarm CONFIG REQUIRED)
add_executable(arm_example arm_example.cpp)
target_link_libraries(arm_example PRIVATE flexarm::flexarm)
