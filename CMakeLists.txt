cmake_minimum_required(VERSION 3.22)
project(optionher VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# All dependencies come from Debian 12 packages (scripts/setup installs them).
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Bullet REQUIRED)
find_package(Torch REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
include(GoogleTest)
enable_testing()

# Warnings for project code only (LibTorch's headers are noisy, so they are SYSTEM includes).
set(OPTIONHER_WARNINGS -Wall -Wextra -Wno-unused-parameter)

# CMake's FindBullet module reports no version: read it from the headers for provenance.json.
if(NOT BULLET_VERSION_STRING)
  find_file(OPTIONHER_BT_SCALAR LinearMath/btScalar.h PATHS ${BULLET_INCLUDE_DIRS} NO_DEFAULT_PATH)
  file(STRINGS ${OPTIONHER_BT_SCALAR} bt_version REGEX "#define BT_BULLET_VERSION [0-9]+")
  string(REGEX MATCH "[0-9]+" bt_version "${bt_version}")
  math(EXPR bt_major "${bt_version} / 100")
  math(EXPR bt_minor "${bt_version} % 100")
  set(BULLET_VERSION_STRING "${bt_major}.${bt_minor}")
endif()

# Bullet's CMake config exposes variables, not targets: wrap them once.
add_library(optionher_bullet INTERFACE)
target_include_directories(optionher_bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
target_link_libraries(optionher_bullet INTERFACE BulletDynamics BulletCollision LinearMath)
target_link_directories(optionher_bullet INTERFACE ${BULLET_LIBRARY_DIRS})

# MuJoCo (Debian's libmujoco-dev) for the Fetch envs' "mujoco" engine only (envs/fetch/mujoco_*).
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(optionher_mujoco INTERFACE)
target_include_directories(optionher_mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(optionher_mujoco INTERFACE ${MUJOCO_LIBRARY})
# Tests of the MuJoCo engine read Gymnasium-Robotics' Fetch model files from here when it exists
# (the project does not ship them) and are skipped otherwise.
set(OPTIONHER_FETCH_TEST_ASSETS "${PROJECT_SOURCE_DIR}/../shared/reference/mujoco_fetch_assets"
    CACHE PATH "gymnasium_robotics/envs/assets for the MuJoCo engine's tests")

# LibTorch as a SYSTEM dependency, only for learner code.
add_library(optionher_torch INTERFACE)
target_include_directories(optionher_torch SYSTEM INTERFACE ${TORCH_INCLUDE_DIRS})
target_link_libraries(optionher_torch INTERFACE ${TORCH_LIBRARIES})

# Every part of the project is an OBJECT library so that self-registering plugin files are never
# dropped by the linker. An executable must link each object library it needs *directly*
# (objects do not propagate transitively); OPTIONHER_ALL_OBJECTS lists them all in link order.
set(OPTIONHER_ALL_OBJECTS "" CACHE INTERNAL "")
function(optionher_object_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_library(${name} OBJECT ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${OPTIONHER_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_LINK})
  set(OPTIONHER_ALL_OBJECTS ${OPTIONHER_ALL_OBJECTS} ${name} CACHE INTERNAL "")
endfunction()

# A GoogleTest executable registered with ctest. LINK names the object libraries it needs;
# LABELS marks long tests (e.g. "learning") that the default suite still runs.
function(optionher_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LINK;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${OPTIONHER_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} GTest::gtest GTest::gtest_main Threads::Threads)
  target_compile_definitions(${name} PRIVATE OPTIONHER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             OPTIONHER_FETCH_TEST_ASSETS="${OPTIONHER_FETCH_TEST_ASSETS}"
                                             OPTIONHER_BINARY="$<TARGET_FILE:optionher>")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()

# Plugin folders are discovered, not listed: adding a plugin never edits a CMakeLists.txt outside
# its own folder. Each folder's CMakeLists.txt calls optionher_plugin(...) and optionher_test(...).
#   optionher_plugin(SOURCES a.cc b.cc)          -> LibTorch-free object library optionher_plugins
#   optionher_plugin(TORCH SOURCES a.cc b.cc)    -> LibTorch object library optionher_learners
function(optionher_plugin)
  cmake_parse_arguments(ARG "TORCH" "" "SOURCES" ${ARGN})
  # The two libraries are created by their first plugin, so a build without any stays valid.
  if(ARG_TORCH)
    set(target optionher_learners)
    set(deps optionher_core optionher_torch Eigen3::Eigen)
  else()
    set(target optionher_plugins)
    set(deps optionher_core optionher_bullet Eigen3::Eigen)
  endif()
  if(NOT TARGET ${target})
    optionher_object_library(${target} SOURCES LINK ${deps})
  endif()
  foreach(src ${ARG_SOURCES})
    target_sources(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${src})
  endforeach()
endfunction()

macro(optionher_add_plugin_folders parent)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${PROJECT_SOURCE_DIR}/${parent} ${PROJECT_SOURCE_DIR}/${parent}/*)
  list(SORT children)
  foreach(child ${children})
    if(EXISTS ${PROJECT_SOURCE_DIR}/${parent}/${child}/CMakeLists.txt)
      add_subdirectory(${parent}/${child})
    endif()
  endforeach()
endmacro()

# While developing, a folder whose code is in flux can be left out: -DOPTIONHER_SKIP="plugins".
set(OPTIONHER_SKIP "" CACHE STRING "top-level plugin folders (envs, plugins) to leave out of this build")

add_subdirectory(core)
# Every plugin folder contributes to one of two object libraries: LibTorch-free plugins (envs,
# wrappers, relabel strategies, executors) and learners (LibTorch).
foreach(folder envs plugins)
  if(folder IN_LIST OPTIONHER_SKIP)
    continue()
  elseif(EXISTS ${PROJECT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})  # a folder may also organise its children itself
  else()
    optionher_add_plugin_folders(${folder})
  endif()
endforeach()
add_subdirectory(analysis)
add_subdirectory(core/cli)
add_subdirectory(tests)
