# GoogleTest unit tests of the ROS-free core (catkin's run_tests, or ctest in a plain-CMake
# build) and, with ROS, rostests of the nodelets.

if(OGR3MOT_WITH_TORCH)
  # TorchScript fixture scripted by Python at build time, loaded by the C++ test.
  set(SEGMENT_SUM_MODEL ${CMAKE_CURRENT_BINARY_DIR}/segment_sum.pt)
  set(SEGMENT_SUM_EXPECTED ${CMAKE_CURRENT_BINARY_DIR}/segment_sum_expected.json)
  add_custom_command(
    OUTPUT ${SEGMENT_SUM_MODEL} ${SEGMENT_SUM_EXPECTED}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/make_segment_sum_model.py
            --model ${SEGMENT_SUM_MODEL} --expected ${SEGMENT_SUM_EXPECTED}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/make_segment_sum_model.py
    COMMENT "Scripting the TorchScript test fixture")
  # An NMP model that raises on graphs of more than 5 detections (the nodelet's fault test).
  set(THROWING_MODEL ${CMAKE_CURRENT_BINARY_DIR}/throwing_nmp.pt)
  add_custom_command(
    OUTPUT ${THROWING_MODEL}
    # The network class comes from the source tree's tools package (no venv at build time).
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/scripts
            /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/make_throwing_model.py
            --model ${THROWING_MODEL}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/make_throwing_model.py
            ${PROJECT_SOURCE_DIR}/scripts/ogr3mot_tools/nmp.py
    COMMENT "Scripting the throwing NMP model fixture")
  add_custom_target(ogr3mot_test_fixtures
                    DEPENDS ${SEGMENT_SUM_MODEL} ${SEGMENT_SUM_EXPECTED} ${THROWING_MODEL})
endif()

if(NOT OGR3MOT_WITH_ROS)
  find_package(GTest REQUIRED)
endif()

function(ogr3mot_unit_test name)
  if(OGR3MOT_WITH_ROS)
    catkin_add_gtest(${name} unit/${name}.cpp)
    target_link_libraries(${name} ${ARGN} ${GTEST_MAIN_LIBRARIES})
  else()
    add_executable(${name} unit/${name}.cpp)
    target_link_libraries(${name} ${ARGN} GTest::gtest_main)
    add_test(NAME ${name} COMMAND ${name})
  endif()
  target_compile_definitions(${name} PRIVATE
    OGR3MOT_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    OGR3MOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

if(OGR3MOT_WITH_CORE)
  ogr3mot_unit_test(test_object_class ogr3mot_core)
  ogr3mot_unit_test(test_box ogr3mot_core)
  ogr3mot_unit_test(test_detection_validator ogr3mot_core)
  ogr3mot_unit_test(test_pcl_kdtree ogr3mot_core ${PCL_LIBRARIES})
  target_include_directories(test_pcl_kdtree PRIVATE ${PCL_INCLUDE_DIRS})
  ogr3mot_unit_test(test_kalman_bank ogr3mot_core)
  ogr3mot_unit_test(test_graph_builder ogr3mot_core)
  ogr3mot_unit_test(test_assignment_search ogr3mot_core)
  ogr3mot_unit_test(test_tracker ogr3mot_core)
  ogr3mot_unit_test(test_residual_tracks ogr3mot_core)
  ogr3mot_unit_test(test_id_continuity ogr3mot_core)
  ogr3mot_unit_test(test_tracker_memory ogr3mot_core)
  ogr3mot_unit_test(test_sequence_io ogr3mot_core nlohmann_json::nlohmann_json)
  ogr3mot_unit_test(test_pipeline_config ogr3mot_core)
  ogr3mot_unit_test(test_graph_padding ogr3mot_base)
endif()
if(OGR3MOT_WITH_BEV)
  ogr3mot_unit_test(test_bev_renderer ogr3mot_bev)
endif()
if(OGR3MOT_WITH_TORCH)
  ogr3mot_unit_test(test_torch_model ogr3mot_torch ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
  add_dependencies(test_torch_model ogr3mot_test_fixtures)
endif()

if(NOT OGR3MOT_WITH_ROS)
  return()
endif()
find_package(rostest REQUIRED)

add_rostest_gtest(test_detection_filter_ros ros/detection_filter.test ros/test_detection_filter.cpp)
target_link_libraries(test_detection_filter_ros ${catkin_LIBRARIES})
add_dependencies(test_detection_filter_ros ${PROJECT_NAME}_generate_messages_cpp ogr3mot_nodelets)

# The adapters of optional message packages (test/msgs builds stand-ins where Debian has none).
function(ogr3mot_adapter_rostest target launch source package adapter)
  add_rostest_gtest(${target} ${launch} ${source})
  target_include_directories(${target} PRIVATE ${${package}_INCLUDE_DIRS})
  target_link_libraries(${target} ogr3mot_nodelets ${catkin_LIBRARIES} ${${package}_LIBRARIES})
  add_dependencies(${target} ${adapter})
endfunction()
if(OGR3MOT_WITH_VISION_MSGS)
  ogr3mot_adapter_rostest(test_vision_msgs_adapter_ros ros/vision_msgs_adapter.test
    ros/test_vision_msgs_adapter.cpp vision_msgs ogr3mot_vision_msgs_adapter)
endif()
if(OGR3MOT_WITH_JSK)
  ogr3mot_adapter_rostest(test_jsk_adapters_ros ros/jsk_adapters.test ros/test_jsk_adapters.cpp
    jsk_recognition_msgs ogr3mot_jsk_adapters)
endif()
if(OGR3MOT_WITH_AUTOWARE)
  ogr3mot_adapter_rostest(test_autoware_adapters_ros ros/autoware_adapters.test
    ros/test_autoware_adapters.cpp autoware_msgs ogr3mot_autoware_adapters)
endif()

if(OGR3MOT_WITH_TORCH)  # its fault case runs a TorchScript model
  add_rostest_gtest(test_tracker_pipeline_ros ros/tracker_pipeline.test ros/test_tracker_pipeline.cpp)
  target_link_libraries(test_tracker_pipeline_ros ${catkin_LIBRARIES})
  add_dependencies(test_tracker_pipeline_ros ${PROJECT_NAME}_generate_messages_cpp ogr3mot_nodelets
                   ogr3mot_test_fixtures)
  target_compile_definitions(test_tracker_pipeline_ros PRIVATE
    OGR3MOT_THROWING_MODEL="${THROWING_MODEL}" OGR3MOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Callbacks, reset, reconfigure and unload from several threads (under TSan: scripts/tsan.sh).
add_rostest_gtest(test_tracker_threads_ros ros/tracker_threads.test ros/test_tracker_threads.cpp)
target_link_libraries(test_tracker_threads_ros ${catkin_LIBRARIES})
add_dependencies(test_tracker_threads_ros ${PROJECT_NAME}_generate_messages_cpp ogr3mot_nodelets)

# The shipped regression bag through the whole nodelet pipeline (heuristic and learned classifier).
add_rostest(ros/bag_regression_heuristic.test DEPENDENCIES ogr3mot_nodelets)
add_rostest(ros/bag_regression_nmp.test DEPENDENCIES ogr3mot_nodelets)
# dynamic_reconfigure: the .cfg's ranges are the tracker's; the server starts from the YAML.
catkin_add_gtest(test_tracker_tuning ros/test_tracker_tuning.cpp)
target_link_libraries(test_tracker_tuning ogr3mot_core ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
add_dependencies(test_tracker_tuning ${PROJECT_NAME}_gencfg)
add_rostest(ros/tracker_tuning.test DEPENDENCIES ogr3mot_nodelets)
# Tracks also in a second frame (~output_frame) for planners.
add_rostest(ros/local_tracks.test DEPENDENCIES ogr3mot_nodelets)
# The nodelet (lockstep replay) and the offline CLI give the same tracks on the same frames.
add_rostest(ros/cli_equality.test DEPENDENCIES ogr3mot_nodelets ogr3mot_track)
add_rostest(ros/cli_equality_nmp.test DEPENDENCIES ogr3mot_nodelets ogr3mot_track)
# tracker.launch takes the classifier and model from the config unless an argument overrides them.
add_rostest(ros/launch_config.test DEPENDENCIES ogr3mot_nodelets)
add_rostest(ros/launch_default.test DEPENDENCIES ogr3mot_nodelets)
# Simulated time (/use_sim_time, /clock): tracked under the frames' stamps, timed on the ROS clock.
add_rostest(ros/sim_time.test DEPENDENCIES ogr3mot_nodelets)
# The plain node's start-up failures end it with status 1 and the reason.
add_rostest(ros/node_exit.test DEPENDENCIES ogr3mot_tracker_node)
# 20,000 frames with resets, time jumps, tf gaps and bursts: heap, books and ids (soak_check.py).
add_rostest(ros/soak.test DEPENDENCIES ogr3mot_nodelets)
