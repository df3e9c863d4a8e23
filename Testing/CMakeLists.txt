# Tests: core (no VTK), filter (VTK), rendering (image regression under Xvfb), plugin
# (pvpython), the Python package and examples, and the command-line tool. Every test that
# renders runs under the xvfb-run command of lt_xvfb_run (below) and holds RESOURCE_LOCK xvfb.
find_package(GTest REQUIRED)
find_program(XVFB_RUN xvfb-run)
# lt_xvfb_run(<var> [<screen>]): the xvfb-run command for one test (screen default
# 1280x1024x24). Xvfb gets -noreset: by default it resets when its last client disconnects, and
# a client connecting during the reset fails with "bad X server connection" (pvpython's
# rendering-capabilities probe disconnects just before its render window connects). Each test
# starts from a display number of its own: xvfb-run -a takes the lowest number without a lock
# file, which the server of the previous test may still be leaving. (RESOURCE_LOCK xvfb keeps
# two searches from racing.)
set_property(GLOBAL PROPERTY LT_XVFB_NEXT 200)
function(lt_xvfb_run var)
  if (NOT XVFB_RUN)
    message(FATAL_ERROR "xvfb-run is needed by the tests that render (scripts/install-deps.sh installs it)")
  endif ()
  set(screen 1280x1024x24)
  if (ARGC GREATER 1)
    set(screen "${ARGV1}")
  endif ()
  get_property(number GLOBAL PROPERTY LT_XVFB_NEXT)
  math(EXPR next "${number} + 4")
  set_property(GLOBAL PROPERTY LT_XVFB_NEXT ${next})
  set(${var} "${XVFB_RUN}" -a -n ${number} -s "-screen 0 ${screen} -noreset" PARENT_SCOPE)
endfunction ()
# LT_PVBATCH_TWO_RANKS: pvbatch on two MPI ranks, for the tests of pieces (empty without MPI
# or pvbatch). OpenMPI refuses to start more ranks than cores without --oversubscribe, and as
# root without --allow-run-as-root. Such tests get label "mpi" (not "plugin" or "python"): the
# sanitizer build's preloaded runtimes do not go through mpiexec.
find_program(MPIEXEC_PROGRAM mpiexec)
find_program(PVBATCH pvbatch)
set(LT_PVBATCH_TWO_RANKS)
if (MPIEXEC_PROGRAM AND PVBATCH)
  set(LT_PVBATCH_TWO_RANKS "${CMAKE_COMMAND}" -E env OMPI_MCA_rmaps_base_oversubscribe=1
    "${MPIEXEC_PROGRAM}" -n 2 --oversubscribe --allow-run-as-root "${PVBATCH}")
endif ()
include(GoogleTest)
set(LT_DATA_DIR "${LT_SOURCE_DIR}/Data")
add_subdirectory(Core)
add_subdirectory(Filter)
add_subdirectory(Corpus)
add_subdirectory(Fuzz)
if (LT_CAD_MODULE)
  add_subdirectory(CAD)
endif ()
if (TARGET LatticeTriangulationCADShape)
  add_subdirectory(CADCheck)
endif ()
if (LT_WITH_PARAVIEW)
  add_subdirectory(Rendering)
  add_subdirectory(Tools)
  add_subdirectory(Python)
endif ()
if (LT_WRAP_PYTHON)
  add_subdirectory(PythonPackage)
endif ()
