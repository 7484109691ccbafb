swarmtrack_core_library(assignment
  SOURCES assignment_problem.cc assignment_solver.cc murty_ranker.cc
  DEPS swarmtrack_io)

swarmtrack_add_test(assignment_test.cc LIBS swarmtrack_assignment)
