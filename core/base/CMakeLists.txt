swarmtrack_core_library(base
  SOURCES error.cc progress.cc
  DEPS Threads::Threads)
