if(NOT TARGET surface_march_algo)
  return()
endif()
perspecta_add_test(test_occlusion_surface_march SOURCES test_surface_march.cpp test_conformance.cpp
  LIBRARIES surface_march_algo)
