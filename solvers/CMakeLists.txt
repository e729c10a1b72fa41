# Root solvers: generic h(u) = 0, nothing of herding. Each optional backend is
# its own file family; when its library is off, its no_<library>.cc stub
# defines the same factory so every build has the same API and registry.
add_library(herdbench_solvers
  backend_descriptor.cc
  backend_table.cc
  builtin_backends.cc
  capability.cc
  root_solver.cc
  solve_refusal.cc
  solve_report.cc
  solver_errors.cc
  solver_options.cc
  solver_registry.cc
  solution_quality.cc
  penalized_residual.cc
  unavailable_root_solver.cc
  lm_root_solver.cc
  lm_adaptive_root_solver.cc
  eigen_hybrid_root_solver.cc
  eigen_hybrid_direct_solver.cc
  qp/dense_qp.cc
  qp/goldfarb_idnani_qp.cc
)
target_link_libraries(herdbench_solvers PUBLIC herdbench_flags Eigen3::Eigen)

# Test only (HERDBENCH_TEST_SLOWDOWN, the regression gate's self-test): extra
# work in lm's iteration loop. Defined on this one file, so every other object
# is identical to a normal build's and the compiler cache reuses it.
if(HERDBENCH_TEST_SLOWDOWN)
  message(WARNING "HERDBENCH_TEST_SLOWDOWN is ON: the lm backend is deliberately "
                  "slowed (test only; never publish results of this build)")
  set_property(SOURCE lm_root_solver.cc APPEND PROPERTY
               COMPILE_DEFINITIONS HERDBENCH_TEST_SLOWDOWN_SPINS=250)
endif()

if(HERDBENCH_WITH_CERES)
  target_sources(herdbench_solvers PRIVATE ceres_tiny_root_solver.cc ceres_root_solver.cc
                                           ceres_direct_solver.cc)
  target_link_libraries(herdbench_solvers PRIVATE Ceres::ceres)
else()
  target_sources(herdbench_solvers PRIVATE no_ceres.cc)
endif()

if(HERDBENCH_WITH_NLOPT)
  target_sources(herdbench_solvers PRIVATE nlopt_slsqp_root_solver.cc nlopt_lsq_root_solver.cc
                                           nlopt_direct_solver.cc
                                           qp/nlopt_slsqp_qp.cc)
  target_link_libraries(herdbench_solvers PRIVATE NLopt::nlopt)
else()
  target_sources(herdbench_solvers PRIVATE no_nlopt.cc qp/no_nlopt_qp.cc)
endif()

if(HERDBENCH_WITH_IPOPT)
  target_sources(herdbench_solvers PRIVATE ipopt_adapter.cc ipopt_root_solver.cc
                                           ipopt_direct_solver.cc)
  target_link_libraries(herdbench_solvers PRIVATE PkgConfig::IPOPT)
  target_compile_definitions(herdbench_solvers PRIVATE HAVE_CSTDDEF)
else()
  target_sources(herdbench_solvers PRIVATE no_ipopt.cc)
endif()

if(HERDBENCH_WITH_KINSOL)
  target_sources(herdbench_solvers PRIVATE kinsol_adapter.cc kinsol_root_solver.cc
                                           kinsol_direct_solver.cc)
  target_link_libraries(herdbench_solvers PRIVATE
    SUNDIALS::kinsol_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
else()
  target_sources(herdbench_solvers PRIVATE no_kinsol.cc)
endif()

# Dense QP backends (solvers/qp/): the built-in active-set method always;
# dlib's box-constrained QP on the dual when HERDBENCH_WITH_DLIB=ON.
if(HERDBENCH_WITH_DLIB)
  target_sources(herdbench_solvers PRIVATE qp/dlib_qp.cc)
  target_link_libraries(herdbench_solvers PRIVATE dlib::dlib)
else()
  target_sources(herdbench_solvers PRIVATE qp/no_dlib_qp.cc)
endif()

# Not installed (implementation details): the dense kernels, each library's
# adapter shared by a backend and its direct solver (and NLopt's backend
# workspace; these include the libraries' own headers), the warm-start
# constants, the built-in list and its docs table, the stubs.
file(GLOB _herdbench_solver_adapters RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_adapter.h)
herdbench_internal_headers(
  small_dense_kernels.h lower_normal_product.h warm_start_settings.h
  builtin_backends.h backend_table.h unavailable_root_solver.h
  nlopt_backend_workspace.h checked_residual.h qp/qp_backend_factories.h
  qp/unavailable_qp_solver.h
  ${_herdbench_solver_adapters})
