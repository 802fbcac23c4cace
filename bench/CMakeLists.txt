# One outline frame of the sample DEM (837k triangles) at 1920x1080, and the exporter that hands
# the same mesh and camera to Blender for the Freestyle comparison (bench/freestyle/compare.sh).
add_executable(tsun_bench_outline outline_frame_bench.cpp)
target_compile_definitions(tsun_bench_outline PRIVATE TSUN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(tsun_bench_outline PRIVATE tsun_styles tsun_core benchmark::benchmark)
tsun_link_image_code(tsun_bench_outline)

add_executable(tsun_bench_export export_for_blender.cpp)
target_compile_definitions(tsun_bench_export PRIVATE TSUN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(tsun_bench_export PRIVATE tsun_styles tsun_core)
tsun_link_image_code(tsun_bench_export)

# The brush alone: 10,000 strokes on a 1920x1080 sheet (issue 3's speed goal).
add_executable(tsun_bench_brush brush_bench.cpp)
target_link_libraries(tsun_bench_brush PRIVATE tsun_core benchmark::benchmark)
tsun_link_image_code(tsun_bench_brush)

# Ink diffusion of the sample's frame at 1080p, beside a plain copy of as many bytes (issue 4).
add_executable(tsun_bench_diffusion diffusion_bench.cpp)
target_compile_definitions(tsun_bench_diffusion PRIVATE TSUN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(tsun_bench_diffusion PRIVATE tsun_styles tsun_core benchmark::benchmark)
tsun_link_image_code(tsun_bench_diffusion)

# The surface analysis of the sample DEM refined once, about 3.3 million triangles (issue 5).
add_executable(tsun_bench_prepare prepare_bench.cpp)
target_compile_definitions(tsun_bench_prepare PRIVATE TSUN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(tsun_bench_prepare PRIVATE tsun_styles tsun_core benchmark::benchmark)
tsun_link_image_code(tsun_bench_prepare)

# The four-style painting at 1080p, beside Freestyle's outlines (issue 6).
add_executable(tsun_bench_painting painting_bench.cpp)
target_compile_definitions(tsun_bench_painting PRIVATE TSUN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(tsun_bench_painting PRIVATE tsun_styles tsun_core benchmark::benchmark)
tsun_link_image_code(tsun_bench_painting)

# How a frame reads as a painting (issue 14's goals), from its EXR: build/bin/tsun_look FRAME.exr
add_executable(tsun_look ${CMAKE_SOURCE_DIR}/tools/look/tsun_look.cpp)
target_include_directories(tsun_look PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_link_libraries(tsun_look PRIVATE OpenImageIO::OpenImageIO fmt::fmt)
