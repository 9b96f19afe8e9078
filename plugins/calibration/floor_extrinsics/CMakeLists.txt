# calibration.floor_extrinsics: T_R_K's tilt and height from the floor plane (paper A §III-E).
find_package(PCL 1.10 REQUIRED COMPONENTS common sample_consensus segmentation)
add_library(floor_extrinsics_algo STATIC floor_extrinsics.cpp)
target_include_directories(floor_extrinsics_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(floor_extrinsics_algo SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(floor_extrinsics_algo PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(floor_extrinsics_algo PUBLIC perspecta_sdk TBB::tbb
  PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_SEGMENTATION_LIBRARIES})
perspecta_add_plugin(calibration_floor_extrinsics SOURCES node.cpp LIBRARIES floor_extrinsics_algo)
