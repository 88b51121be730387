cmake_minimum_required(VERSION 3.25)
project(swarmswitch VERSION 0.1.0 LANGUAGES CXX)

# ccache when it is installed (the build scripts install it). Keyed on paths relative to the
# source tree (CCACHE_BASEDIR, and no working directory in the hash), so a fresh clone elsewhere,
# as CI makes for every run, reuses the objects an earlier clone compiled.
find_program(SWARM_CCACHE ccache)
if(SWARM_CCACHE)
    set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${SWARM_CCACHE})
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# ASan + UBSan over everything this tree compiles (launch/test-sanitized.sh, issue 10): any
# finding aborts the test that made it. Third-party libraries (Fast DDS, yaml-cpp, OpenSSL) stay
# uninstrumented; ASan still sees their heap through its malloc.
option(SWARM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets (test/fuzz/, test/fuzz/run.sh): clang only. Everything is compiled with
# coverage instrumentation and ASan + UBSan; only the fuzz targets link libFuzzer's main.
option(SWARM_FUZZ "Build the libFuzzer targets of test/fuzz (clang only)" OFF)
if(SWARM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SWARM_FUZZ=ON needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: configure a "
                        "separate build directory with -DCMAKE_CXX_COMPILER=clang++-14 (test/fuzz/run.sh does)")
endif()
if(SWARM_SANITIZE OR SWARM_FUZZ)
    set(SWARM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    add_compile_options(${SWARM_SANITIZER_FLAGS})
    add_link_options(${SWARM_SANITIZER_FLAGS})
endif()
if(SWARM_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Strict warnings for our own code only (generated DDS types are compiled without them).
add_library(swarm_warnings INTERFACE)
target_compile_options(swarm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Werror=return-type)
option(SWARM_WERROR "Treat warnings as errors" ON)
if(SWARM_WERROR)
    target_compile_options(swarm_warnings INTERFACE -Werror)
endif()
if(SWARM_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 with -fsanitize=address reports -Wmaybe-uninitialized inside std::variant's move
    # constructor (the contract's events), a false positive of the instrumented code; the
    # uninstrumented build keeps the warning.
    target_compile_options(swarm_warnings INTERFACE -Wno-maybe-uninitialized)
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
