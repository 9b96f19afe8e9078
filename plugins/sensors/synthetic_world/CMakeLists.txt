# sensor.synthetic_world: rendered RGB-D with a Kinect-like noise model and exact ground truth.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)

add_library(synthetic_world_algo STATIC
  src/appearance.cpp
  src/depth_noise.cpp
  src/head_model.cpp
  src/makehuman_head.cpp
  src/mesh.cpp
  src/motion.cpp
  src/obj_loader.cpp
  src/parametric_head.cpp
  src/ray_caster.cpp
  src/renderer.cpp
  src/scene_generator.cpp
  src/scene_parser.cpp
  src/truth_message.cpp
  src/world.cpp)
target_include_directories(synthetic_world_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(synthetic_world_algo PUBLIC perspecta_sdk Eigen3::Eigen PRIVATE yaml-cpp opencv_core opencv_imgcodecs)

perspecta_add_plugin(sensor_synthetic_world SOURCES node.cpp LIBRARIES synthetic_world_algo)

# Scene preview (PNG + printed ground truth), for scene authors.
find_package(OpenCV REQUIRED COMPONENTS imgproc)
add_executable(synthetic_render_scene tools/render_scene.cpp)
target_link_libraries(synthetic_render_scene PRIVATE synthetic_world_algo opencv_core opencv_imgcodecs opencv_imgproc)
