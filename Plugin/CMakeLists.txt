# The ParaView plugin: server-manager XML over the LatticeTriangulation::Filters module.
paraview_add_plugin(LatticeTriangulation
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES LatticeTriangulation::Filters
  SERVER_MANAGER_XML LatticeTriangulation.xml
  XML_DOCUMENTATION OFF)
