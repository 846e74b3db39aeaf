# One library per pipeline stage; data flows one way: images -> saliency -> attention -> stereo
# -> commands. The smart binary (cli/) is a thin layer over them.
add_subdirectory(core)
add_subdirectory(head)
add_subdirectory(camera)
add_subdirectory(sim)
foreach(stage saliency attention stereo calibration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
