# Evader models, herds, references and the herding problem h, J_u, J_x.
add_library(herdbench_models
  evader_parameters.cc
  gritsbot.cc
  herd.cc
  herd_evaluator.cc
  herding_problem.cc
  references.cc
)
target_link_libraries(herdbench_models PUBLIC herdbench_flags Eigen3::Eigen)
if(HERDBENCH_WITH_CERES)
  target_sources(herdbench_models PRIVATE herd_autodiff.cc)
  # Only Ceres' header-only Jet is used; link for its include directories.
  target_link_libraries(herdbench_models PRIVATE Ceres::ceres)
else()
  target_sources(herdbench_models PRIVATE no_autodiff.cc)
endif()
