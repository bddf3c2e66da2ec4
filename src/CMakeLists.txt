# Pipeline stages, upstream first. A stage may depend only on stages listed before it
# (see ARCHITECTURE.md). A stage folder without a CMakeLists.txt is not built yet.
set(SITFLY_STAGES
  common
  campaign
  reduction
  synth
  aero
  identification
  body
  atmosphere
  jumplog
  simulation
  export
  validation
  uncertainty
  report
  pipeline)
foreach(stage IN LISTS SITFLY_STAGES)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt")
    add_subdirectory(${stage})
  endif()
endforeach()
add_subdirectory(cli)
if(SITFLY_BUILD_PYTHON)
  add_subdirectory(python)  # the Python module: binds the stages, like cli
endif()
