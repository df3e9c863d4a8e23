# Python wrapping of the project's VTK modules: package `latticetriangulation`, beside VTK's own
# `vtkmodules` (ParaView's in pvpython/pvbatch, VTK 9.1's in python3). README "Python".
vtk_module_python_default_destination(LT_PYTHON_DESTINATION)
set(LT_PYTHON_DESTINATION "${LT_PYTHON_DESTINATION}" PARENT_SCOPE)
vtk_module_wrap_python(
  MODULES ${lt_modules}
  TARGET LatticeTriangulation::Python
  PYTHON_PACKAGE "latticetriangulation"
  MODULE_DESTINATION "${LT_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)
# The package: imports every wrapped module's classes.
configure_file(__init__.py
  "${CMAKE_BINARY_DIR}/${LT_PYTHON_DESTINATION}/latticetriangulation/__init__.py" COPYONLY)
install(FILES __init__.py DESTINATION "${LT_PYTHON_DESTINATION}/latticetriangulation")
