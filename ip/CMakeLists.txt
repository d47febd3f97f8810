# One folder per vision IP, each with a CMakeLists.txt of its own: its
# algorithm core (a library of plain C++, no SystemC, that models, tests and
# tools link), its scenario section (into slamvp_scenario) and its model
# (into slamvp_core). A new IP's folder is picked up here by itself.
file(GLOB SLAMVP_IP_FOLDERS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder ${SLAMVP_IP_FOLDERS})
  if(EXISTS ${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
