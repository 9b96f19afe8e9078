# The dynamic template tracker shared by tracker.weighted_template and tracker.template
# (one class, a use_depth_weights switch). Included by both plugin folders; defined once.
if(NOT TARGET template_tracking_algo)
  add_library(template_tracking_algo STATIC
    ${CMAKE_CURRENT_LIST_DIR}/src/weighted_ncc.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/depth_weight_mask.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/dark_marker_locator.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/dynamic_template_tracker.cpp
    ${CMAKE_CURRENT_LIST_DIR}/src/template_tracker_node.cpp)
  # The NCC numerator's AVX2 path is written as multiply-adds, which GCC fuses into FMA
  # instructions (one rounding instead of two) only from -O2 on: -ffp-contract=fast acts in a
  # pass that -O1 skips. At -O1 (the sanitizer build) every score rounded differently and the
  # tracks, and what is learnt from them, moved (docs/reliability.md). The kernel is compiled at
  # -O3 with contraction in every build type, so that no build's answers depend on its -O.
  set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/src/weighted_ncc.cpp PROPERTIES COMPILE_OPTIONS "-O3;-ffp-contract=fast")
  target_include_directories(template_tracking_algo PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
  target_link_libraries(template_tracking_algo PUBLIC perspecta_sdk)
  set_target_properties(template_tracking_algo PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endif()
