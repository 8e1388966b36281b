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

# Every part of the project is a library whose self-registering plugin files must never be dropped
# by the linker. By default each is a shared library, linked with --no-as-needed so a binary loads
# every library it names, and a binary is not relinked when only a library it loads changed
# (CMAKE_LINK_DEPENDS_NO_SHARED): an edit to one source recompiles it and relinks its library
# only, not the 30 binaries that use it. OPTIONHER_SHARED_LIBS=OFF builds OBJECT libraries linked
# into each binary instead (one self-contained executable; every edit relinks every binary that
# uses it). Either way an executable names each library it needs *directly* (objects do not
# propagate transitively); OPTIONHER_ALL_OBJECTS lists them all in link order.
option(OPTIONHER_SHARED_LIBS "shared project libraries: an edit relinks one library, not every binary" ON)
if(OPTIONHER_SHARED_LIBS)
  set(OPTIONHER_LIBRARY_KIND SHARED)
  set(CMAKE_LINK_DEPENDS_NO_SHARED ON)
  add_link_options(LINKER:--no-as-needed)
else()
  set(OPTIONHER_LIBRARY_KIND OBJECT)
endif()
set(OPTIONHER_ALL_OBJECTS "" CACHE INTERNAL "")
function(optionher_object_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_library(${name} ${OPTIONHER_LIBRARY_KIND} ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${OPTIONHER_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_LINK})
  set(OPTIONHER_ALL_OBJECTS ${OPTIONHER_ALL_OBJECTS} ${name} CACHE INTERNAL "")
endfunction()

# A GoogleTest executable registered with ctest. LINK names the project libraries it needs;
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
#   optionher_plugin(SOURCES a.cc b.cc)          -> LibTorch-free library optionher_plugins
#   optionher_plugin(ENV SOURCES a.cc b.cc)      -> env library optionher_envs (Bullet, MuJoCo)
#   optionher_plugin(TORCH SOURCES a.cc b.cc)    -> LibTorch library optionher_learners
# The three libraries are created at the top level before any plugin folder (below), so their
# objects sit in one place whichever folders exist: a new folder never moves them (which would
# recompile every one of them).
function(optionher_plugin)
  cmake_parse_arguments(ARG "TORCH;ENV" "" "SOURCES" ${ARGN})
  if(ARG_TORCH AND ARG_ENV)
    message(FATAL_ERROR "optionher_plugin: an env never sees LibTorch: pass TORCH or ENV, not both")
  elseif(ARG_TORCH)
    set(target optionher_learners)
  elseif(ARG_ENV)
    set(target optionher_envs)
  else()
    set(target optionher_plugins)
  endif()
  foreach(src ${ARG_SOURCES})
    target_sources(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${src})
  endforeach()
endfunction()

# optionher_add_plugin_folders(envs): every child folder with a CMakeLists.txt, found again by the
# next build when one appears (cmake/plugin_folders_test.cmake checks it).
include(cmake/plugin_folders.cmake)
add_test(NAME BuildFindsNewPluginFolders
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/plugin_folders_test
                 -DGENERATOR=${CMAKE_GENERATOR} -P ${PROJECT_SOURCE_DIR}/cmake/plugin_folders_test.cmake)

# While developing, a folder whose code is in flux can be left out: -DOPTIONHER_SKIP="plugins".
set(OPTIONHER_SKIP "" CACHE STRING "top-level plugin folders (envs, plugins) to leave out of this build")

add_subdirectory(core)
# Every plugin folder contributes to one of three libraries: envs (envs/), LibTorch-free
# plugins (wrappers, relabel strategies, executors) and learners (LibTorch).
optionher_object_library(optionher_envs SOURCES LINK optionher_core optionher_bullet optionher_mujoco)
optionher_object_library(optionher_plugins SOURCES LINK optionher_core optionher_bullet Eigen3::Eigen)
optionher_object_library(optionher_learners SOURCES LINK optionher_core optionher_torch Eigen3::Eigen)
foreach(folder envs plugins)
  if(NOT folder IN_LIST OPTIONHER_SKIP)
    optionher_add_plugin_folders(${folder})
  endif()
endforeach()
# CMake needs a source in every library: one left without plugins (OPTIONHER_SKIP) gets an empty one.
foreach(library optionher_envs optionher_plugins optionher_learners)
  get_target_property(sources ${library} SOURCES)
  if(NOT sources)
    file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/${library}_empty.cc CONTENT "// no plugin of this kind in this build\n")
    target_sources(${library} PRIVATE ${PROJECT_BINARY_DIR}/${library}_empty.cc)
  endif()
endforeach()
add_subdirectory(analysis)
add_subdirectory(core/cli)
add_subdirectory(tests)
