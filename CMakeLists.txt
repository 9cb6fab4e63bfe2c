cmake_minimum_required(VERSION 3.16)
project(switchopt_testbed LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

option(SWITCHOPT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SWITCHOPT_BENCHMARKS "Build the Google Benchmark programs (never run by ctest)" ON)
# Unity builds and precompiled headers (both on by default without ccache): cmake/build_speed.cmake.
include(cmake/build_speed.cmake)
if(SWITCHOPT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- MuJoCo 2.2.2. Debian's config lists a non-existent /usr/include/libqhull_r/ include dir
# (libmujoco-dev does not depend on libqhull-dev); the public headers never include qhull.
find_package(mujoco 2.2 CONFIG REQUIRED)
if(NOT EXISTS "/usr/include/libqhull_r")
  get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  list(FILTER _mj_inc EXCLUDE REGEX "libqhull_r")
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_inc}")
endif()

find_package(Ceres 2.1 CONFIG REQUIRED)
# Debian's Ceres target points at the static archive; link the shared library instead.
if(EXISTS "/usr/lib/x86_64-linux-gnu/libceres.so.3")
  set_target_properties(Ceres::ceres PROPERTIES
    IMPORTED_LOCATION_RELEASE "/usr/lib/x86_64-linux-gnu/libceres.so.3")
endif()
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(urdfdom CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
# SQLite 3 (Debian libsqlite3-dev): `report` writes the bench as an OMPL benchmark database (tools/cli/benchmark_db.h).
find_package(SQLite3 REQUIRED)
# OMPL 1.5.2 (the OMPL peers, planner/ompl_*). Its config has no imported target; OMPL_LIBRARIES names the
# Boost serialization/filesystem/system libraries by path (libompl-dev does not depend on their -dev
# packages: tools/setup.sh installs them). Its pkg-config file is broken in this version. The include list
# carries /usr/include, which as -isystem would break libstdc++'s #include_next: it is dropped.
find_package(ompl REQUIRED)
set(SWITCHOPT_OMPL_INCLUDE_DIRS ${OMPL_INCLUDE_DIRS})
list(REMOVE_ITEM SWITCHOPT_OMPL_INCLUDE_DIRS "/usr/include")

# Where the project's own data (URDF, scene files) lives; SWITCHOPT_DATA_DIR in the environment overrides it.
add_compile_definitions(SWITCHOPT_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(models)
add_subdirectory(sim)
add_subdirectory(planner)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()

switchopt_apply_precompiled_headers()
