# A program that embeds colony's simulation library, built against an installed colony:
#   cmake --install build --prefix $HOME/colony
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=$HOME/colony && cmake --build build-examples
cmake_minimum_required(VERSION 3.20)
project(colony_examples LANGUAGES C)
set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
find_package(colony 0.1 REQUIRED)
add_executable(embed embed.c)
add_executable(run_scene run_scene.c)
target_compile_options(run_scene PRIVATE -Wall -Wextra)
target_link_libraries(run_scene PRIVATE colony::sim)
target_compile_options(embed PRIVATE -Wall -Wextra)
target_link_libraries(embed PRIVATE colony::sim)
