# The thin CLI: one file per subcommand plus options.hpp helpers; links every stage.
get_property(_stage_libs GLOBAL PROPERTY SITFLY_STAGE_LIBS)
add_executable(sitfly
  main.cpp options.cpp option_domain.cpp progress.cpp montecarlo_options.cpp flight_options.cpp
  synth.cpp reduce.cpp identify.cpp export.cpp body.cpp simulate.cpp validate.cpp sweep.cpp
  log.cpp report.cpp pipeline.cpp)
target_link_libraries(sitfly PRIVATE ${_stage_libs} Boost::program_options fmt::fmt)
target_include_directories(sitfly PRIVATE ${PROJECT_SOURCE_DIR}/src)
sitfly_apply_flags(sitfly)
