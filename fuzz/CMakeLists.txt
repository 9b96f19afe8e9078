# Fuzz targets of the readers and parsers (issue 16); the function is in PerspectaFuzz.cmake.
# The seed corpora are generated into ${PERSPECTA_FUZZ_CORPUS_DIR} by make_corpus, from the
# real files in ${PERSPECTA_DATA} and the repository's configs/scenes (never copied into the
# repository); ctest runs it once as the fixture of the replay tests.
find_package(Python3 COMPONENTS Interpreter)
if(PERSPECTA_BUILD_TESTS AND Python3_Interpreter_FOUND)
  add_test(NAME fuzz.make_corpus
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus ${PERSPECTA_FUZZ_CORPUS_DIR})
  set_tests_properties(fuzz.make_corpus PROPERTIES FIXTURES_SETUP perspecta_fuzz_corpus TIMEOUT 300)
endif()

function(perspecta_fuzz_if_built name source library)
  if(TARGET ${library})
    perspecta_add_fuzz_target(${name} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/targets/${source} LIBRARIES ${library}
                              CORPUS ${name})
  endif()
endfunction()

perspecta_fuzz_if_built(config config.cpp perspecta_core)
perspecta_fuzz_if_built(scene scene.cpp synthetic_world_algo)
perspecta_fuzz_if_built(pcd pcd.cpp pcd_player_algo)
perspecta_fuzz_if_built(biwi_depth biwi_depth.cpp biwi_algo)
perspecta_fuzz_if_built(biwi_pose biwi_pose.cpp biwi_algo)
perspecta_fuzz_if_built(release_tree release_tree.cpp forest_algo)
perspecta_fuzz_if_built(forest forest.cpp forest_algo)
perspecta_fuzz_if_built(lasa_mat lasa_mat.cpp lasa_reader_algo)
perspecta_fuzz_if_built(tum_index tum_index.cpp tum_rgbd_algo)
perspecta_fuzz_if_built(icl_index icl_index.cpp icl_nuim_algo)
perspecta_fuzz_if_built(image image.cpp sensor_image_files)
# Issue 18's readers (issue 16): MCAP, a ROS 2 bag's storage (.mcap / .db3), one CDR message.
perspecta_fuzz_if_built(mcap mcap.cpp perspecta_mcap)
perspecta_fuzz_if_built(rosbag2 rosbag2.cpp perspecta_rosbag2)
perspecta_fuzz_if_built(cdr cdr.cpp perspecta_cdr)
# The DDS decoders (issue 13's dds.subscribe, issue 16): Cyclone's checks and deserialisation,
# then the codecs. Its seeds are real encodings, written by fuzz_dds_sample_seeds (a second
# fixture of the corpus; scripts/fuzz runs it too).
if(TARGET dds_bridge)
  perspecta_fuzz_if_built(dds_sample dds_sample.cpp dds_bridge)
  add_executable(fuzz_dds_sample_seeds dds_sample_seeds.cpp)
  target_include_directories(fuzz_dds_sample_seeds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                             ${CMAKE_SOURCE_DIR}/tests/plugins/transport/dds)
  target_link_libraries(fuzz_dds_sample_seeds PRIVATE dds_bridge)
  add_dependencies(perspecta_fuzz_targets fuzz_dds_sample_seeds)
  if(PERSPECTA_BUILD_TESTS)
    add_test(NAME fuzz.dds_sample.seeds
             COMMAND fuzz_dds_sample_seeds ${PERSPECTA_FUZZ_CORPUS_DIR}/dds_sample)
    set_tests_properties(fuzz.dds_sample.seeds PROPERTIES FIXTURES_SETUP perspecta_fuzz_corpus TIMEOUT 120)
  endif()
endif()
