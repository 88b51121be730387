cmake_minimum_required(VERSION 3.25)
project(swarmswitch VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Strict warnings for our own code only (generated DDS types are compiled without them).
add_library(swarm_warnings INTERFACE)
target_compile_options(swarm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Werror=return-type)
option(SWARM_WERROR "Treat warnings as errors" ON)
if(SWARM_WERROR)
    target_compile_options(swarm_warnings INTERFACE -Werror)
endif()
# Logs are flushed (whole lines, one write) at the end of every tick; OFF only to measure what
# that costs (test/bench/flush_bench.sh), never for runs (issue 10).
option(SWARM_LOG_FLUSH "Flush the event logs, fire log and trace every tick" ON)
if(SWARM_LOG_FLUSH)
    target_compile_definitions(swarm_warnings INTERFACE SWARM_LOG_FLUSH=1)
else()
    target_compile_definitions(swarm_warnings INTERFACE SWARM_LOG_FLUSH=0)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(GTest REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

enable_testing()
include(GoogleTest)

add_subdirectory(common)
add_subdirectory(config)
add_subdirectory(msgs)
add_subdirectory(world)
add_subdirectory(node)
add_subdirectory(run)
add_subdirectory(test)
