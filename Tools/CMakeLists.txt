# lattice-triangulate: the command-line tool for batch work.
add_executable(lattice-triangulate lattice-triangulate.cxx)
target_link_libraries(lattice-triangulate PRIVATE
  LatticeTriangulation::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonComputationalGeometry VTK::FiltersSources
  VTK::IOXML VTK::IOGeometry VTK::IOPLY VTK::IOImage VTK::IOLegacy
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
target_compile_options(lattice-triangulate PRIVATE ${LT_WARNING_FLAGS})
vtk_module_autoinit(TARGETS lattice-triangulate MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
install(TARGETS lattice-triangulate RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
