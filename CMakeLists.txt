cmake_minimum_required(VERSION 3.25)
project(Photic VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PHOTIC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PHOTIC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PHOTIC_BUILD_BENCH "Build photic-bench (Google Benchmark)" ON)
option(PHOTIC_FUZZ "Build the mesh loaders' libFuzzer targets (clang; fuzz/CMakeLists.txt)" OFF)

if(PHOTIC_FUZZ)
  # Every object instrumented for libFuzzer's coverage and AddressSanitizer;
  # only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
  set(PHOTIC_BUILD_BENCH OFF)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

if(PHOTIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMesh REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(embree 3 REQUIRED)
# Eigen and Spectra (header-only): the strokes stage's sparse eigensolve (SPEC 4.3) and tests.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spectra CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# OpenCV (Debian's libopencv-dev): Canny and the filters of the photo stage,
# and cv::pencilSketch as its baseline; private to photic_core, so no public
# header sees it (docs/photo.md).
find_package(OpenCV REQUIRED COMPONENTS core imgproc photo)
# nanoflann (header-only kd-tree): the approximate nearest-neighbour search of
# the synthesis stage's image analogies (SPEC §6, docs/synthesis.md).
find_package(nanoflann CONFIG REQUIRED)
# nifticlib (Debian's libnifti-dev): the reference NIfTI-1/-2 reader of the
# volume stage (.nii, .nii.gz; docs/volumes.md). libnifti2 reads both
# versions; the NIfTI-1-only libniftiio would clash with it symbol for symbol.
# Found by hand: Debian 12's NIFTIConfig.cmake is unusable (its targets name
# /usr/lib/libznz.so.3.0.0 without the multiarch folder and tools the -dev
# package does not ship, so find_package(NIFTI CONFIG) stops the configure).
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(NIFTI_ZNZ_LIBRARY znz REQUIRED)
add_library(photic_nifti INTERFACE)
target_include_directories(photic_nifti SYSTEM INTERFACE ${NIFTI_INCLUDE_DIR})
target_link_libraries(photic_nifti INTERFACE ${NIFTI2_LIBRARY} ${NIFTI_ZNZ_LIBRARY})
# zlib: the compressed blocks of MetaImage, VTK XML and gzipped INRIMAGE files.
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# ---- the core library: every stage of the pipeline -------------------------
# PHOTIC_ONLY_MODULES (developer aid): build only these src/ and tests/ folders,
# e.g. -DPHOTIC_ONLY_MODULES="core;mesh", while other modules are in progress.
set(PHOTIC_ONLY_MODULES "" CACHE STRING "Build only these modules (empty: all)")
if(PHOTIC_ONLY_MODULES)
  set(PHOTIC_CORE_SOURCES "")
  foreach(m ${PHOTIC_ONLY_MODULES})
    file(GLOB msrc CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${m}/*.cpp)
    list(APPEND PHOTIC_CORE_SOURCES ${msrc})
  endforeach()
else()
  file(GLOB PHOTIC_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/*.cpp)
endif()
add_library(photic_core STATIC ${PHOTIC_CORE_SOURCES})
target_include_directories(photic_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_include_directories(photic_core SYSTEM PRIVATE ${OPENMESH_INCLUDE_DIRS})
target_compile_options(photic_core PRIVATE -Wall -Wextra)
target_compile_definitions(photic_core PRIVATE _USE_MATH_DEFINES)
target_link_libraries(photic_core
  PUBLIC TBB::tbb
  PRIVATE OpenMeshCore OpenMeshTools nlohmann_json::nlohmann_json embree Eigen3::Eigen Spectra::Spectra nanoflann::nanoflann
          OpenImageIO::OpenImageIO PkgConfig::CAIRO opencv_core opencv_imgproc opencv_photo
          photic_nifti ZLIB::ZLIB)

if(PHOTIC_FUZZ)
  add_subdirectory(fuzz)
endif()

# ---- shells -----------------------------------------------------------------
if(PHOTIC_ONLY_MODULES)
  set(PHOTIC_BUILD_BENCH OFF)
else()
add_executable(photic-render app/photic-render/main.cpp app/photic-render/parse.cpp app/photic-render/stroke_flags.cpp
  app/photic-render/style_flags.cpp app/photic-render/from_image.cpp
  app/photic-render/example_flags.cpp app/photic-render/volume_flags.cpp
  app/photic-render/apply_flags.cpp)
target_link_libraries(photic-render PRIVATE photic_core CLI11::CLI11)
target_compile_options(photic-render PRIVATE -Wall -Wextra)
add_executable(photic-compare app/photic-compare/main.cpp)
target_link_libraries(photic-compare PRIVATE photic_core CLI11::CLI11 PkgConfig::CAIRO nlohmann_json::nlohmann_json)
target_compile_options(photic-compare PRIVATE -Wall -Wextra)
endif()

if(PHOTIC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB PHOTIC_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  add_executable(photic-bench ${PHOTIC_BENCH_SOURCES})
  target_link_libraries(photic-bench PRIVATE photic_core benchmark::benchmark)
endif()

if(PHOTIC_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
  # One test executable per folder of tests/, so a module's tests build and run alone.
  file(GLOB PHOTIC_TEST_DIRS LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/tests/*)
  foreach(dir ${PHOTIC_TEST_DIRS})
    if(IS_DIRECTORY ${dir})
      get_filename_component(name ${dir} NAME)
      file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
      set(wanted ON)
      if(PHOTIC_ONLY_MODULES AND NOT name IN_LIST PHOTIC_ONLY_MODULES)
        set(wanted OFF)
      endif()
      if(srcs AND wanted AND NOT name STREQUAL "data")
        add_executable(test_${name} ${srcs})
        # Eigen for tests that check a solver against a dense reference.
        target_link_libraries(test_${name} PRIVATE photic_core GTest::gtest_main GTest::gmock Eigen3::Eigen)
        target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
        target_compile_definitions(test_${name} PRIVATE
          PHOTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
        gtest_discover_tests(test_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
          PROPERTIES ENVIRONMENT "PHOTIC_RENDER=${PROJECT_BINARY_DIR}/photic-render"
          DISCOVERY_TIMEOUT 60)
        if(TARGET photic-render)
          add_dependencies(test_${name} photic-render)
        endif()
        if(TARGET photic-compare)
          add_dependencies(test_${name} photic-compare)
        endif()
      endif()
    endif()
  endforeach()
endif()

# The volume tests write gzip and zlib streams of their own to read back.
if(TARGET test_volume)
  target_link_libraries(test_volume PRIVATE ZLIB::ZLIB)
endif()

# ---- photic: the interactive GUI (app/photic, shaders/, tests/gui) ----------
# BEGIN photic GUI block. Built when GLFW 3.3, OpenGL and Dear ImGui are found
# (Debian: libglfw3-dev libimgui-dev; libimgui.a holds the GLFW and OpenGL3
# backends). The shaders are embedded into the executable at build time.
if(NOT PHOTIC_ONLY_MODULES)
  find_package(glfw3 3.3 QUIET)
  find_package(OpenGL QUIET COMPONENTS OpenGL)
  pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui)
  find_path(PHOTIC_IMGUI_BACKENDS imgui_impl_glfw.h PATHS ${IMGUI_INCLUDE_DIRS} /usr/include/imgui
            PATH_SUFFIXES backends NO_DEFAULT_PATH)
  if(glfw3_FOUND AND OpenGL_OpenGL_FOUND AND IMGUI_FOUND AND PHOTIC_IMGUI_BACKENDS)
    file(GLOB PHOTIC_GUI_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
    set(PHOTIC_GUI_GENERATED ${PROJECT_BINARY_DIR}/generated/photic)
    add_custom_command(OUTPUT ${PHOTIC_GUI_GENERATED}/photic_shaders.h
      COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PHOTIC_GUI_GENERATED}/photic_shaders.h "-DSHADERS=${PHOTIC_GUI_SHADERS}"
              -P ${PROJECT_SOURCE_DIR}/app/photic/embed_shaders.cmake
      DEPENDS ${PHOTIC_GUI_SHADERS} ${PROJECT_SOURCE_DIR}/app/photic/embed_shaders.cmake
      COMMENT "Embedding shaders/ into photic" VERBATIM)
    file(GLOB PHOTIC_GUI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/photic/*.cpp)
    add_executable(photic ${PHOTIC_GUI_SOURCES} ${PHOTIC_GUI_GENERATED}/photic_shaders.h)
    target_include_directories(photic PRIVATE ${PHOTIC_GUI_GENERATED})
    target_include_directories(photic SYSTEM PRIVATE ${PHOTIC_IMGUI_BACKENDS})
    target_compile_definitions(photic PRIVATE PHOTIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_compile_options(photic PRIVATE -Wall -Wextra)
    target_link_libraries(photic PRIVATE photic_core glfw OpenGL::OpenGL PkgConfig::IMGUI)
  else()
    message(STATUS "photic (GUI) not built: needs GLFW 3.3, OpenGL and Dear ImGui (libglfw3-dev, libimgui-dev)")
  endif()
endif()
# tests/gui becomes test_gui through the loop above; it runs the real program
# (PHOTIC_GUI) and photic-render (PHOTIC_RENDER, from the environment).
if(TARGET test_gui AND TARGET photic)
  add_dependencies(test_gui photic)
  target_compile_definitions(test_gui PRIVATE PHOTIC_GUI="$<TARGET_FILE:photic>")
endif()
# END photic GUI block
