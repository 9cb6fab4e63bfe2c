# Build speed: unity builds and precompiled headers. Answers are the same either way; only compile time
# differs. Both are on by default, except with a compiler launcher (ccache caches single files: a unity
# batch changes whenever one of its files does, and a compile using a precompiled header is not cached
# without extra sloppiness settings). A clean Release build of everything, CPU time (user + sys) on this
# 2-core machine, the four one after the other under the same load (2026-12-17): neither 512 s,
# precompiled headers 459 s, unity 381 s, both 341 s.
#
# Unity builds: each library's sources are compiled eight to a translation unit, so the Eigen, Ceres and
# MuJoCo templates they share are instantiated and optimized once per batch instead of once per file.
# Files of one library must then not define the same name in their anonymous namespaces: the compiler
# reports it as a redefinition in Unity/unity_N_cxx.cxx; share the helper or rename it.
if(NOT DEFINED CMAKE_UNITY_BUILD AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_UNITY_BUILD ON)
endif()
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

# Precompiled headers (SWITCHOPT_PCH): the standard library, Eigen, Ceres, MuJoCo and nlohmann::json headers
# are parsed once per group of targets, not once per translation unit (-fsyntax-only of a file including
# only <ceres/ceres.h> took 1.2 s here, <nlohmann/json.hpp> 1.1 s, <Eigen/Dense> 0.9 s, under load).
# Libraries share one precompiled header (REUSE_FROM switchopt_pch), tests another (with GoogleTest). GCC
# refuses a precompiled header built with other options (-Winvalid-pch says so) and then parses as usual,
# so a mismatch costs time, never correctness.
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(_switchopt_pch_default OFF)
else()
  set(_switchopt_pch_default ON)
endif()
option(SWITCHOPT_PCH "Precompiled standard, Eigen, Ceres, MuJoCo and json headers" ${_switchopt_pch_default})

set(SWITCHOPT_PCH_LIBRARY_HEADERS
  <algorithm> <array> <cmath> <cstdint> <functional> <map> <memory> <mutex> <optional> <set> <sstream>
  <string> <thread> <unordered_map> <utility> <vector>
  <Eigen/Core> <Eigen/Geometry> <ceres/ceres.h> <mujoco/mujoco.h> <nlohmann/json.hpp>)

# The compile definitions the Ceres headers come with (glog's and gflags'): a precompiled header is used only
# where they are defined as when it was built, so every target using it gets them, Ceres user or not.
function(switchopt_ceres_definitions out)
  set(defs "")
  foreach(dep glog::glog gflags)
    if(TARGET ${dep})
      get_target_property(d ${dep} INTERFACE_COMPILE_DEFINITIONS)
      if(d)
        list(APPEND defs ${d})
      endif()
    endif()
  endforeach()
  set(${out} ${defs} PARENT_SCOPE)
endfunction()

# `libraries` (static libraries) and `tests` (executables under tests/: tests and benchmarks): target names.
function(switchopt_precompile_headers libraries tests)
  switchopt_ceres_definitions(ceres_defs)
  foreach(t ${libraries} ${tests})
    target_compile_definitions(${t} PRIVATE ${ceres_defs})
  endforeach()
  set(stub ${PROJECT_BINARY_DIR}/switchopt_pch_stub.cc)
  file(WRITE ${stub} "// The translation unit the shared precompiled headers are built from.\n")
  add_library(switchopt_pch OBJECT ${stub})
  target_link_libraries(switchopt_pch PRIVATE Eigen3::Eigen Ceres::ceres mujoco::mujoco nlohmann_json::nlohmann_json)
  target_precompile_headers(switchopt_pch PRIVATE ${SWITCHOPT_PCH_LIBRARY_HEADERS})
  foreach(t ${libraries})
    target_precompile_headers(${t} REUSE_FROM switchopt_pch)
  endforeach()
  if(tests)
    add_library(switchopt_test_pch OBJECT ${stub})
    target_link_libraries(switchopt_test_pch PRIVATE Eigen3::Eigen Ceres::ceres mujoco::mujoco
                          nlohmann_json::nlohmann_json GTest::gtest)
    target_precompile_headers(switchopt_test_pch PRIVATE ${SWITCHOPT_PCH_LIBRARY_HEADERS} <gtest/gtest.h>)
    foreach(t ${tests})
      # Benchmarks do not link GoogleTest (the test header is built with its definitions): the library one.
      get_target_property(links ${t} LINK_LIBRARIES)
      if("GTest::gtest_main" IN_LIST links)
        target_precompile_headers(${t} REUSE_FROM switchopt_test_pch)
      else()
        target_precompile_headers(${t} REUSE_FROM switchopt_pch)
      endif()
    endforeach()
  endif()
endfunction()

# Every static library of the project, and every executable under tests/ (tests and benchmarks).
function(switchopt_targets_under dir type out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  set(found "")
  foreach(t ${targets})
    get_target_property(t_type ${t} TYPE)
    if(t_type STREQUAL type)
      list(APPEND found ${t})
    endif()
  endforeach()
  foreach(d ${subdirs})
    switchopt_targets_under(${d} ${type} sub)
    list(APPEND found ${sub})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

# Call at the end of the top-level CMakeLists.txt, after every target is defined.
function(switchopt_apply_precompiled_headers)
  if(NOT SWITCHOPT_PCH)
    return()
  endif()
  switchopt_targets_under(${PROJECT_SOURCE_DIR} STATIC_LIBRARY libraries)
  set(tests "")
  if(BUILD_TESTING)
    switchopt_targets_under(${PROJECT_SOURCE_DIR}/tests EXECUTABLE tests)
  endif()
  switchopt_precompile_headers("${libraries}" "${tests}")
endfunction()
