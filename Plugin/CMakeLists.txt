# The ParaView plugin: server-manager XML over the LatticeTriangulation::Filters module, and the
# CAD reader (LatticeTriangulation::IOCAD, its XML beside it in IO/CAD) when that is built.
set(_lt_plugin_modules LatticeTriangulation::Filters)
set(_lt_plugin_xml LatticeTriangulation.xml)
if (LT_CAD_MODULE)
  list(APPEND _lt_plugin_modules LatticeTriangulation::IOCAD)
  list(APPEND _lt_plugin_xml "${LT_SOURCE_DIR}/IO/CAD/CADReader.xml")
endif ()
paraview_add_plugin(LatticeTriangulation
  VERSION "${PROJECT_VERSION}"
  REQUIRED_ON_SERVER
  MODULES ${_lt_plugin_modules}
  SERVER_MANAGER_XML ${_lt_plugin_xml}
  XML_DOCUMENTATION OFF)
