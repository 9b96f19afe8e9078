perspecta_add_test(test_objects_tabletop SOURCES test_classifier.cpp test_tabletop.cpp test_components.cpp
  LIBRARIES tabletop_algo)
if(TARGET synthetic_world_algo)
  perspecta_add_test(test_objects_tabletop_scenes SOURCES test_tabletop_scenes.cpp
    LIBRARIES tabletop_algo synthetic_world_algo)
endif()
