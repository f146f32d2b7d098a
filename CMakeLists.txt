# RotLab: the rotation core, built natively (GoogleTest under ctest) or, under
# emcmake, as the WebAssembly module that js/ loads.
cmake_minimum_required(VERSION 3.16)
project(rotlab CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ROTLAB_TESTS "Build the native GoogleTest suites" ON)
option(ROTLAB_FUZZ "Build the libFuzzer target (clang only)" OFF)

# GLM. Natively its CMake config is fine. Under emscripten, find_package(glm)
# would add -isystem /usr/include and drag the host's glibc headers into the
# wasm build, so we point at a folder that holds nothing but a glm symlink.
if(EMSCRIPTEN)
  set(GLM_ONLY_DIR ${CMAKE_BINARY_DIR}/glm-include)
  file(MAKE_DIRECTORY ${GLM_ONLY_DIR})
  if(NOT EXISTS ${GLM_ONLY_DIR}/glm)
    file(CREATE_LINK /usr/include/glm ${GLM_ONLY_DIR}/glm SYMBOLIC)
  endif()
  add_library(glm_headers INTERFACE IMPORTED)
  set_target_properties(glm_headers PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${GLM_ONLY_DIR})
else()
  find_package(glm CONFIG REQUIRED)
  add_library(glm_headers INTERFACE)
  target_link_libraries(glm_headers INTERFACE glm::glm)
endif()

add_library(rotlab_core STATIC
  cpp/rotlab/atan2.cpp
  cpp/rotlab/message.cpp
  cpp/rotlab/vector.cpp
  cpp/rotlab/quaternion.cpp
  cpp/rotlab/matrix.cpp
  cpp/rotlab/euler.cpp
  cpp/rotlab/axis_angle.cpp
  cpp/rotlab/interpolation.cpp
  cpp/rotlab/parse.cpp
  cpp/rotlab/rotation_text.cpp
  cpp/rotlab/analysis.cpp
  cpp/rotlab/lie.cpp
  cpp/rotlab/lecture.cpp
  cpp/rotlab/rotvec_paths.cpp
  cpp/rotlab/sequences.cpp
  cpp/api/check.cpp
  cpp/api/api.cpp
  cpp/api/batch.cpp)
target_include_directories(rotlab_core PUBLIC cpp)
target_link_libraries(rotlab_core PUBLIC glm_headers)
# The core never throws (see cpp/rotlab/result.hpp); GLM's double types must
# stay double, and exact IEEE semantics matter for the numerics.
target_compile_options(rotlab_core PUBLIC -fno-exceptions -Wall -Wextra -fno-fast-math -ffp-contract=off)
# GLM_FORCE_EXPLICIT_CTOR: without it a dvec3 silently converts to a quaternion
# (read as Euler angles), so a call with the wrong overload still compiles.
target_compile_definitions(rotlab_core PUBLIC GLM_FORCE_CTOR_INIT GLM_FORCE_EXPLICIT_CTOR)

if(EMSCRIPTEN)
  # -flto lets each export inline its api function, the checks and the math
  # across files, so that a single call costs little more than its math
  # (bench/single.cjs: 20-30% of a call's time in wasm).
  # The batch loops take two items at a time in wasm SIMD lanes
  # (cpp/api/batch.cpp, rotlab/kernels.hpp). Only that file: elsewhere
  # -msimd128's auto-vectorisation made the core slower. And that file
  # without -flto: in Emscripten 3.1.6 -flto with -msimd128 miscompiled slerp.
  target_compile_options(rotlab_core PRIVATE -flto)
  set_source_files_properties(cpp/api/batch.cpp PROPERTIES COMPILE_OPTIONS "-msimd128;-fno-lto")
  # wire.gen.cpp is generated from wire/ (scripts/gen-wire.mjs, npm run gen).
  add_executable(rotlab_wasm cpp/bindings/wire.cpp cpp/bindings/wire.gen.cpp cpp/bindings/batch_exports.cpp)
  target_compile_options(rotlab_wasm PRIVATE -flto)
  target_link_libraries(rotlab_wasm PRIVATE rotlab_core)
  set_target_properties(rotlab_wasm PROPERTIES OUTPUT_NAME rotlab_core SUFFIX ".js")
  target_link_options(rotlab_wasm PRIVATE
    -O3
    -flto
    -sMODULARIZE=1
    -sEXPORT_NAME=createRotLabCore
    -sENVIRONMENT=web,worker,node
    -sALLOW_MEMORY_GROWTH=1
    -sFILESYSTEM=0
    # No eval: the site runs under script-src 'self' 'wasm-unsafe-eval'.
    -sDYNAMIC_EXECUTION=0
    # A library must not install process-wide handlers: they would report a
    # user's own uncaught errors as the module's.
    -sNODEJS_CATCH_EXIT=0
    -sNODEJS_CATCH_REJECTION=0
    -sINCOMING_MODULE_JS_API=wasmBinary,locateFile,print,printErr)
  return()
endif()

if(ROTLAB_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB ROTLAB_NATIVE_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/native/*_test.cpp)
  add_executable(rotlab_native_tests ${ROTLAB_NATIVE_TESTS})
  target_link_libraries(rotlab_native_tests PRIVATE rotlab_core GTest::gtest GTest::gtest_main quadmath)
  # The reference uses __float128, a GNU extension.
  target_compile_options(rotlab_native_tests PRIVATE -fext-numeric-literals)
  target_compile_options(rotlab_native_tests PRIVATE -fexceptions)
  gtest_discover_tests(rotlab_native_tests DISCOVERY_TIMEOUT 60)
endif()

if(ROTLAB_FUZZ)
  add_executable(parse_fuzzer cpp/fuzz/parse_fuzzer.cpp)
  target_link_libraries(parse_fuzzer PRIVATE rotlab_core)
  target_compile_options(parse_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -g)
  target_link_options(parse_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  # parseRotation (cpp/rotlab/rotation_text.hpp), with its own invariants
  add_executable(rotation_text_fuzzer cpp/fuzz/rotation_text_fuzzer.cpp)
  target_link_libraries(rotation_text_fuzzer PRIVATE rotlab_core)
  target_compile_options(rotation_text_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -g)
  target_link_options(rotation_text_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_options(rotlab_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined -g)
endif()
