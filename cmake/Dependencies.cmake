# Every dependency comes from a Debian 12 package. The workarounds below are the traps listed in
# ../shared/docs/conventions.md; each says which package it is for.

find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(Imath REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(nlohmann_json REQUIRED)
# libtiff (libtiff-dev): only to check TIFF height maps are complete; OIIO reads them.
find_package(TIFF REQUIRED)
# The EXR's zip blocks are deflated by ISA-L (libisal-dev) and libdeflate (libdeflate-dev), the
# rest by zlib (zlib1g-dev): src/tsun/output/zip_deflate.h. Debian ships ISA-L and libdeflate
# with pkg-config files only.
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)
# glTF 2.0 cameras and meshes: Debian builds tinygltf as a shared library (README.Debian).
find_package(TinyGLTF REQUIRED)

# Drops include directories a Debian target names but that do not exist; CMake's generate
# step fails on them.
function(tsun_drop_missing_includes target)
  get_target_property(_inc ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set(_ok "")
  foreach(_dir IN LISTS _inc)
    if(EXISTS "${_dir}" OR _dir MATCHES "^\\$<")
      list(APPEND _ok "${_dir}")
    endif()
  endforeach()
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_ok}")
endfunction()

# Debian puts OpenColorIOConfig.cmake straight into /usr/share/cmake, so the config computes
# its prefix as / and names /include.
find_package(OpenColorIO REQUIRED CONFIG PATHS /usr/share/cmake)
tsun_drop_missing_includes(OpenColorIO::OpenColorIO)

# OpenImageIO's target names /usr/include/opencv4, which only exists with OpenCV's headers.
find_package(OpenImageIO REQUIRED CONFIG)
tsun_drop_missing_includes(OpenImageIO::OpenImageIO)

# OpenSubdiv's CMake config names static libraries Debian does not ship (libosd-dev):
# make our own imported target from the header and the shared CPU library.
find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
find_library(OSD_CPU_LIBRARY osdCPU REQUIRED)
add_library(tsun_opensubdiv INTERFACE)
target_include_directories(tsun_opensubdiv SYSTEM INTERFACE ${OSD_INCLUDE_DIR})
target_link_libraries(tsun_opensubdiv INTERFACE ${OSD_CPU_LIBRARY})

# OpenMesh 9 from libopenmesh-dev.
find_package(OpenMesh REQUIRED)
add_library(tsun_openmesh INTERFACE)
if(TARGET OpenMeshCore)
  target_link_libraries(tsun_openmesh INTERFACE OpenMeshCore)
else()
  find_library(OPENMESH_CORE_LIBRARY OpenMeshCore REQUIRED)
  target_link_libraries(tsun_openmesh INTERFACE ${OPENMESH_CORE_LIBRARY})
endif()
target_compile_definitions(tsun_openmesh INTERFACE _USE_MATH_DEFINES)

if(TSUN_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(TSUN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
