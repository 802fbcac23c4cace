cmake_minimum_required(VERSION 3.25)
project(tsun VERSION 0.1.0 LANGUAGES CXX)

option(TSUN_BUILD_TESTS "Build the tests" ON)
option(TSUN_BUILD_BENCH "Build the benchmarks" ON)
option(TSUN_FUZZ "Build the libFuzzer targets (clang; the sanitize preset)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/StartupOrder.cmake)

configure_file(src/tsun/version.h.in ${CMAKE_BINARY_DIR}/generated/tsun/version.h @ONLY)

# The library, in the order a frame flows through it.
add_library(tsun_core STATIC
  src/tsun/core/error.cpp
  src/tsun/core/hash.cpp
  src/tsun/core/cache_folder.cpp
  src/tsun/core/cache_file.cpp
  src/tsun/core/huge_pages.cpp
  src/tsun/core/image_io.cpp
  src/tsun/core/path.cpp
  src/tsun/core/budget.cpp
  src/tsun/core/params.cpp
  src/tsun/core/yaml_reader.cpp
  src/tsun/core/config_path.cpp
  src/tsun/core/presets.cpp
  src/tsun/style/registry.cpp
  src/tsun/style/plugin.cpp
  src/tsun/style/streamline_strokes.cpp
  src/tsun/style/texture_style.cpp
  src/tsun/scene/frames.cpp
  src/tsun/scene/scene_file.cpp
  src/tsun/scene/camera.cpp
  src/tsun/scene/camera_file.cpp
  src/tsun/scene/gltf_file.cpp
  src/tsun/terrain/mesh.cpp
  src/tsun/terrain/height_grid.cpp
  src/tsun/terrain/ascii_grid_reader.cpp
  src/tsun/terrain/mesh_file_reader.cpp
  src/tsun/terrain/registry.cpp
  src/tsun/terrain/subdivision.cpp
  src/tsun/terrain/terrain.cpp
  src/tsun/terrain/terrain_cache.cpp
  src/tsun/surface/topology.cpp
  src/tsun/surface/analysis.cpp
  src/tsun/surface/surface_cache.cpp
  src/tsun/view/shadow_map.cpp
  src/tsun/view/shadow_cache.cpp
  src/tsun/view/view_buffers.cpp
  src/tsun/view/outline_paths.cpp
  src/tsun/view/surface_layers.cpp
  src/tsun/brush/cardinal_spline.cpp
  src/tsun/brush/brush_params.cpp
  src/tsun/brush/bristles.cpp
  src/tsun/brush/bristle_sums.cpp
  src/tsun/brush/hairy_brush.cpp
  src/tsun/brush/strokes_file.cpp
  src/tsun/paper/canvas.cpp
  src/tsun/paper/paper_params.cpp
  src/tsun/paper/paper_sheet.cpp
  src/tsun/paper/paper_cache.cpp
  src/tsun/paper/diffusion.cpp
  src/tsun/paper/paper_setup.cpp
  src/tsun/paper/blot.cpp
  src/tsun/picture/contour.cpp
  src/tsun/picture/painting_mesh.cpp
  src/tsun/picture/texture_strokes.cpp
  src/tsun/picture/painting_file.cpp
  src/tsun/picture/picture_strokes.cpp
  src/tsun/output/colour.cpp
  src/tsun/output/atomic_file.cpp
  src/tsun/output/cryptomatte.cpp
  src/tsun/output/painting.cpp
  src/tsun/output/zip_deflate.cpp
  src/tsun/render/ink.cpp
  src/tsun/render/mattes.cpp
  src/tsun/render/mist.cpp
  src/tsun/render/frame.cpp
)
target_include_directories(tsun_core PUBLIC src ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(tsun_core PRIVATE TSUN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_options(tsun_core PRIVATE -Wall -Wextra)
# The brush's inner loops: sqrt need not set errno (tsun never reads it), so it stays one
# instruction. Results are unchanged; only the error reporting of libm calls is dropped.
set_source_files_properties(src/tsun/brush/hairy_brush.cpp src/tsun/brush/bristle_sums.cpp
                            PROPERTIES COMPILE_OPTIONS -fno-math-errno)
target_link_libraries(tsun_core PUBLIC
  fmt::fmt yaml-cpp TBB::tbb Imath::Imath OpenColorIO::OpenColorIO
  tsun_opensubdiv tsun_openmesh TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
  PkgConfig::ISAL PkgConfig::LIBDEFLATE ZLIB::ZLIB ${CMAKE_DL_LIBS})

# The code that calls OpenImageIO (core/image_io.h): built into the module tsun_image.so, which
# the command loads beside its own start, and linked straight into the tests and benchmarks
# (tsun_link_image_code). Debian's OpenImageIO needs 260 libraries; the command no longer waits
# for them before main.
add_library(tsun_image_objects OBJECT
  src/tsun/core/image_io_module.cpp
  src/tsun/core/image_file.cpp
  src/tsun/terrain/height_map_reader.cpp
  src/tsun/picture/picture.cpp
  src/tsun/picture/mesh_guide.cpp
  src/tsun/output/exr_writer.cpp
  src/cmd/info.cpp
)
set_target_properties(tsun_image_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(tsun_image_objects PRIVATE -Wall -Wextra)
# libtiff (TIFF::TIFF): only to check TIFF height maps are complete; OpenImageIO reads them.
# tsun_styles: `tsun info` lists the styles a scene names.
target_link_libraries(tsun_image_objects PUBLIC tsun_core tsun_styles OpenImageIO::OpenImageIO TIFF::TIFF)
add_library(tsun_image MODULE $<TARGET_OBJECTS:tsun_image_objects>)
set_target_properties(tsun_image PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
                                                   ${CMAKE_BINARY_DIR}/lib/tsun)
# tsun's own functions come from the executable that loads it (ENABLE_EXPORTS below).
target_link_libraries(tsun_image PRIVATE OpenImageIO::OpenImageIO TIFF::TIFF OpenColorIO::OpenColorIO
                      fmt::fmt TBB::tbb Imath::Imath)
function(tsun_link_image_code target)
  target_link_libraries(${target} PRIVATE tsun_image_objects)
endfunction()
# libFuzzer's coverage (TSUN_FUZZ, the sanitize preset) only where the fuzzers read input: the
# parsers and readers. The rasteriser, brush, diffusion and styles stay without its comparison
# tracing, so the sanitized test suite runs at ASan's speed.
if(TSUN_FUZZ)
  set(_tsun_fuzzed_sources
    src/tsun/core/error.cpp src/tsun/core/path.cpp src/tsun/core/image_file.cpp
    src/tsun/core/budget.cpp src/tsun/core/params.cpp src/tsun/core/yaml_reader.cpp
    src/tsun/core/config_path.cpp src/tsun/core/presets.cpp src/tsun/style/registry.cpp
    src/tsun/scene/frames.cpp src/tsun/scene/scene_file.cpp src/tsun/scene/camera_file.cpp
    src/tsun/scene/gltf_file.cpp src/tsun/terrain/mesh.cpp src/tsun/terrain/height_grid.cpp
    src/tsun/terrain/height_map_reader.cpp src/tsun/terrain/ascii_grid_reader.cpp
    src/tsun/terrain/mesh_file_reader.cpp src/tsun/terrain/registry.cpp
    src/tsun/surface/surface_cache.cpp src/tsun/brush/brush_params.cpp
    src/tsun/brush/strokes_file.cpp src/tsun/paper/paper_params.cpp
    src/tsun/picture/painting_file.cpp)
  set_property(SOURCE ${_tsun_fuzzed_sources} APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  # A precompiled header must be compiled with the same instrumentation as the file using it.
  set_property(SOURCE ${_tsun_fuzzed_sources} PROPERTY SKIP_PRECOMPILE_HEADERS ON)
endif()

# Precompiled headers (src/tsun/precompiled.h): the standard library, fmt, TBB and Imath are
# parsed once per target rather than once per file. Files built with options of their own
# (-fno-math-errno above, the fuzzers' coverage) parse them as usual.
option(TSUN_PRECOMPILED_HEADERS "Precompile the common headers (faster builds)" ON)
function(tsun_precompile target)
  if(TSUN_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src/tsun/precompiled.h ${ARGN})
  endif()
endfunction()
tsun_precompile(tsun_core)
tsun_precompile(tsun_image_objects)
set_source_files_properties(src/tsun/brush/hairy_brush.cpp src/tsun/brush/bristle_sums.cpp
                            PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

add_subdirectory(plugins/styles)

add_executable(tsun src/cmd/main.cpp src/cmd/progress.cpp src/cmd/output_paths.cpp
  src/cmd/stroke.cpp src/cmd/drop.cpp src/cmd/paint2d.cpp
  src/cmd/stats_json.cpp)
add_dependencies(tsun tsun_image)
target_compile_options(tsun PRIVATE -Wall -Wextra)
tsun_precompile(tsun)
target_link_libraries(tsun PRIVATE tsun_styles tsun_core CLI11::CLI11 nlohmann_json::nlohmann_json
  ${CMAKE_DL_LIBS})
# Plugins (plugins/loadable) take tsun's symbols from the executable.
set_target_properties(tsun PROPERTIES ENABLE_EXPORTS ON)
target_link_options(tsun PRIVATE -Wl,--whole-archive $<TARGET_FILE:tsun_core> -Wl,--no-whole-archive)
tsun_startup_order(tsun_image)  # a quicker load (cmake/StartupOrder.cmake)
add_subdirectory(plugins/loadable)

install(TARGETS tsun RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS tsun_image LIBRARY DESTINATION lib/tsun)  # lib/tsun beside bin/: image_io.cpp
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tsun/config)
install(DIRECTORY samples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/tsun/samples)

if(TSUN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TSUN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
