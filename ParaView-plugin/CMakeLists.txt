# One XML file per filter; every proxy is labelled "TopoRoot <Name>" and sits
# in the "TopoRoot" menu category.
paraview_add_plugin(TopoRoot
  VERSION             "${PROJECT_VERSION}"
  MODULES             TopoRoot::FiltersTopology TopoRoot::FiltersRoot TopoRoot::IO
  SERVER_MANAGER_XML
    BettiNumbers.xml
    HollowStemFill.xml
    ImageStackReader.xml
    RootSkeleton.xml
    TopologicalSimplification.xml)
