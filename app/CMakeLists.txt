add_subdirectory(cli)
if(KNEERING_BUILD_GUI)
  add_subdirectory(gui)
endif()
