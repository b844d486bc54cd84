# One XML file per filter; every proxy is labelled "TopoRoot <Name>" and sits
# in the "TopoRoot" menu category.
paraview_add_plugin(TopoRoot
  VERSION             "${PROJECT_VERSION}"
  MODULES             TopoRoot::FiltersTopology TopoRoot::FiltersRoot TopoRoot::IO
  SERVER_MANAGER_XML
    ArchitectureIO.xml
    BettiNumbers.xml
    HollowStemFill.xml
    ImageStackReader.xml
    RootCycleBreaking.xml
    RootHierarchy.xml
    RootSkeleton.xml
    RootTraits.xml
    TopologicalSimplification.xml)
