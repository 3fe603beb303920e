cmake_minimum_required(VERSION 3.22)
project(glim VERSION 0.1.0 LANGUAGES C CXX)

# ---------------------------------------------------------------------------
# Options
option(GLIM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GLIM_WERROR "Treat warnings as errors" OFF)
option(GLIM_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(GLIM_BENCHMARKS "Build benchmark executables" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every executable lands in build/bin/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Warnings: applied to glim's own targets through glim_warnings; third-party
# headers come in as SYSTEM includes so their warnings do not drown ours.
add_library(glim_warnings INTERFACE)
target_compile_options(glim_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual
  -Wformat=2 -Wimplicit-fallthrough -Wmissing-declarations -Wundef
  $<$<BOOL:${GLIM_WERROR}>:-Werror>)

if(GLIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------
# Dependencies, all from Debian 12 packages (scripts/setup.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(glm CONFIG REQUIRED)                 # libglm-dev
find_package(nlohmann_json CONFIG REQUIRED)       # nlohmann-json3-dev (tinygltf's JSON)
find_package(draco CONFIG REQUIRED)               # libdraco-dev
# OpenImageIO via pkg-config: its Debian CMake config demands the CLI tools and
# Python bindings (openimageio-tools, python3-imath) that glim does not need.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)  # libopenimageio-dev
find_package(embree 3 CONFIG REQUIRED)            # libembree-dev
find_package(Eigen3 CONFIG REQUIRED)              # libeigen3-dev
find_package(GTest CONFIG REQUIRED)               # libgtest-dev
find_package(benchmark CONFIG REQUIRED)           # libbenchmark-dev
find_package(LibXml2 REQUIRED)                    # libxml2-dev (tests read the sweep SVG back)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)        # libegl-dev
pkg_check_modules(GLESV2 REQUIRED IMPORTED_TARGET glesv2)  # libgles-dev (headers)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # libosmesa6-dev
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)       # libtinygltf-dev (header-only use)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)  # libstb-dev
find_program(GLSLANG_VALIDATOR glslangValidator)           # glslang-tools (shader tests)

# glm: radians everywhere, no deprecated API.
add_library(glim_glm INTERFACE)
target_link_libraries(glim_glm INTERFACE glm::glm)
target_compile_definitions(glim_glm INTERFACE GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)

# Project include root: headers are included as "runtime/format/reader.h" etc.
add_library(glim_includes INTERFACE)
target_include_directories(glim_includes INTERFACE ${PROJECT_SOURCE_DIR})

# Helper: a glim library with the shared settings.
function(glim_add_library name)
  add_library(${name} STATIC ${ARGN})
  target_link_libraries(${name} PUBLIC glim_includes PRIVATE glim_warnings)
endfunction()

function(glim_add_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE glim_includes glim_warnings)
endfunction()

# Each part of the tree owns its CMakeLists.txt; the order follows the
# dependency direction platform <- runtime <- cooker <- samples/tests.
enable_testing()
set(GLIM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Third-party test assets (optional)")

foreach(dir platform runtime shaders_gles2 shaders_gl3 cooker samples tests)
  add_subdirectory(${dir})
endforeach()
