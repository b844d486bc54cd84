# One XML file per filter; every proxy is labelled "TopoRoot <Name>" and sits
# in the "TopoRoot" menu category.
paraview_add_plugin(TopoRoot
  VERSION             "${PROJECT_VERSION}"
  MODULES             TopoRoot::FiltersTopology TopoRoot::FiltersRoot TopoRoot::IO
                      TopoRoot::FiltersAnalysis
  SERVER_MANAGER_XML
    ArchitectureIO.xml
    BettiNumbers.xml
    HollowStemFill.xml
    ImageStackReader.xml
    NestedTopologicalSimplification.xml
    RootCycleBreaking.xml
    RootAnalysis.xml
    RootHierarchy.xml
    RootHierarchyEdits.xml
    RootPhantomSource.xml
    RootSkeleton.xml
    RootTraits.xml
    RootWhorls.xml
    TopologicalSimplification.xml
  # On load: arrays named Level get the hierarchy's categorical colours.
  SOURCES             TopoRootLevelColours.cxx TopoRootLevelColours.h
  EXTRA_INCLUDES      TopoRootLevelColours.h
  INITIALIZERS        TopoRootRegisterLevelColours)
target_link_libraries(TopoRoot PRIVATE ParaView::RemotingServerManager)
target_include_directories(TopoRoot PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")

# The same colours as a preset file, next to the plugin, for sessions without
# it (Color Map Editor -> Choose Preset -> Import); pvpython.plugin checks both agree.
configure_file(TopoRootLevels.json
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/TopoRoot/TopoRootLevels.json" COPYONLY)
install(FILES TopoRootLevels.json
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/TopoRoot")

# The edit macros (Macros > Import new macro...), beside the plugin.
file(GLOB _toporoot_macros "${CMAKE_CURRENT_SOURCE_DIR}/Macros/*.py")
install(FILES ${_toporoot_macros}
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/TopoRoot/Macros")
