# The ParaView plugin "TopoRoot", built from ParaView-plugin/ on the modules
# built by TopoRootModules.cmake.
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_SOURCE_DIR}/ParaView-plugin/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS  TOPOROOT_PLUGINS)
paraview_plugin_build(
  PLUGINS             ${TOPOROOT_PLUGINS}
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  AUTOLOAD            TopoRoot)
# Where tests find the plugin library.
set(TOPOROOT_PLUGIN_FILE
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/TopoRoot/TopoRoot.so")
