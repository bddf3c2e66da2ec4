# tests/ mirrors src/: one GoogleTest executable per stage.
foreach(dir architecture common campaign reduction synth aero identification body atmosphere simulation export
            validation uncertainty jumplog report pipeline cli fuzz limits python)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
