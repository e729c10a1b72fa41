# Controllers: the implicit design (a RootSolver per sample) and the explicit
# design (action dynamics and their integrators).
add_library(herdbench_control
  herding_residual.cc
  implicit_controller.cc
  explicit_controller.cc
)
target_link_libraries(herdbench_control PUBLIC herdbench_models herdbench_solvers Boost::headers)
