# Controllers: the implicit design (a RootSolver per sample) and the explicit
# design (action dynamics and their integrators).
add_library(herdbench_control
  controller_choices.cc
  herding_residual.cc
  implicit_controller.cc
  explicit_controller.cc
  unicycle_mapping.cc
  waypoint_controller.cc
  barrier_certificate.cc
)
target_link_libraries(herdbench_control PUBLIC herdbench_models herdbench_solvers Boost::headers)

# Hungarian target assignment: dlib's max_cost_assignment, or a stub that
# throws a clear error when HERDBENCH_WITH_DLIB=OFF.
if(HERDBENCH_WITH_DLIB)
  target_sources(herdbench_control PRIVATE target_assignment.cc)
  target_link_libraries(herdbench_control PRIVATE dlib::dlib)
else()
  target_sources(herdbench_control PRIVATE no_dlib_assignment.cc)
endif()
