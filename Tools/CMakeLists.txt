# lattice-triangulate: the command-line tool for batch work.
add_executable(lattice-triangulate lattice-triangulate.cxx MeshFiles.cxx)
target_link_libraries(lattice-triangulate PRIVATE
  LatticeTriangulation::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonComputationalGeometry VTK::FiltersSources
  VTK::IOXML VTK::IOParallelXML VTK::IOGeometry VTK::IOImage VTK::IOLegacy
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
target_compile_options(lattice-triangulate PRIVATE ${LT_WARNING_FLAGS})
# CAD files (.step, .iges, .brep) through the CAD reader module, when it is built.
if (TARGET LatticeTriangulation::IOCAD)
  target_link_libraries(lattice-triangulate PRIVATE LatticeTriangulation::IOCAD)
  target_compile_definitions(lattice-triangulate PRIVATE LT_WITH_CAD)
endif ()
vtk_module_autoinit(TARGETS lattice-triangulate MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
# Installed, it finds the project's libraries beside it (ParaView's are on the system path).
set_target_properties(lattice-triangulate PROPERTIES
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS lattice-triangulate RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
