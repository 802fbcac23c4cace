# Styles built as shared libraries, loaded only through TSUN_PLUGIN_PATH or --plugin-path. They
# take tsun's own symbols from the executable (which exports them), so they link nothing.
set(TSUN_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins CACHE INTERNAL "")
function(tsun_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${TSUN_PLUGIN_DIR})
  target_include_directories(${name} PRIVATE $<TARGET_PROPERTY:tsun_core,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(${name} PRIVATE Imath::Imath fmt::fmt)
  add_dependencies(${name} tsun)
endfunction()
tsun_add_plugin(ox_hair ox_hair/ox_hair.cpp)
# Installed beside the command's libraries; still loaded only through the plugin path.
install(TARGETS ox_hair LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/tsun/plugins)
