# Loading OpenImageIO, which every farm task pays beside its frame: the module tsun_image.so
# (core/image_io.h), loaded on a thread of its own, binds what the executable once bound
# before main, so the order below is the module's.
#
# Debian's OpenImageIO needs 266 shared libraries (OpenCV, GDAL, OpenVDB, DCMTK, FFmpeg ...), and
# Debian builds most of them to be bound at load (BIND_NOW): ld.so resolves 157,000 symbols before
# main. Each lookup walks the loaded libraries in load order until one defines the symbol, and the
# libraries that bind most of their own symbols (OpenVDB's C++ templates: 57,000 of them) load
# near the end, behind some 200 others. Naming them first among the executable's own DT_NEEDED
# puts them at the front of that order. `tsun --version`: 0.41-0.48 s before, 0.23-0.31 s after.
#
# The list is by bindings received (`LD_DEBUG=bindings tsun --version` on Debian 12). Only
# libraries that OpenImageIO loads anyway are named (checked with ldd), so the process loads no
# library it did not before; one that is missing is skipped. libc and libstdc++ stay where they
# were, after libm, so every C function binds where it did (glibc defines modf and frexp twice).
set(TSUN_STARTUP_FIRST
    openvdb xerces-c-3.2 gdal geos crypto proj OpenImageIO dcmdata poppler gdcmMSFF kmldom sqlite3
    opencv_core netcdf glib-2.0 OpenEXR-3_1 lapack log4cplus-2.0 hdf5_serial Iex-3_1)

function(tsun_startup_order target)
  get_target_property(oiio OpenImageIO::OpenImageIO LOCATION)
  if(NOT oiio)
    return()
  endif()
  execute_process(COMMAND ldd ${oiio} OUTPUT_VARIABLE loaded RESULT_VARIABLE failed ERROR_QUIET)
  if(failed)
    return()
  endif()
  set(first "")
  foreach(name IN LISTS TSUN_STARTUP_FIRST)
    string(REPLACE "." "\\." pattern "${name}")  # the names hold dots, no other regex sign
    if(loaded MATCHES "[\t ]lib${pattern}\\.so[^ ]* => ([^ ]+)")
      list(APPEND first "${CMAKE_MATCH_1}")
    elseif(name STREQUAL "OpenImageIO")
      list(APPEND first "${oiio}")
    endif()
  endforeach()
  if(first)
    target_link_options(${target} BEFORE PRIVATE "LINKER:--push-state,--no-as-needed" ${first}
                        "LINKER:--pop-state")
  endif()
endfunction()
