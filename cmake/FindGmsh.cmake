# Debian's libgmsh-dev ships gmsh.h and libgmsh.so but no CMake config: locate them by hand and
# expose the imported target Gmsh::Gmsh (the C++ API, used by engine/bodyfitted/ to mesh the slit).
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY gmsh)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Gmsh REQUIRED_VARS GMSH_INCLUDE_DIR GMSH_LIBRARY)
if(Gmsh_FOUND AND NOT TARGET Gmsh::Gmsh)
  add_library(Gmsh::Gmsh INTERFACE IMPORTED)
  set_target_properties(Gmsh::Gmsh PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${GMSH_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${GMSH_LIBRARY}")
endif()
