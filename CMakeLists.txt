cmake_minimum_required(VERSION 3.16)
project(ogr3mot LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib std_msgs geometry_msgs visualization_msgs diagnostic_updater
  message_filters std_srvs tf2 tf2_ros tf2_eigen roslib message_generation cv_bridge sensor_msgs)
find_package(Eigen3 REQUIRED)
find_package(PCL REQUIRED COMPONENTS common kdtree search)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
# Debian's libtorch-dev by default; any other libtorch through -DTorch_DIR=<prefix>/share/cmake/Torch.
find_package(Torch REQUIRED)

if(TARGET torch_cuda OR TORCH_CUDA_LIBRARIES)
  set(OGR3MOT_WITH_CUDA ON)
else()
  set(OGR3MOT_WITH_CUDA OFF)
endif()
message(STATUS "ogr3mot: libtorch ${Torch_VERSION} from ${Torch_DIR}, CUDA: ${OGR3MOT_WITH_CUDA}")

add_message_files(FILES
  Detection3D.msg
  Detection3DArray.msg
  Track3D.msg
  Track3DArray.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ogr3mot_core ogr3mot_torch ogr3mot_bev
  CATKIN_DEPENDS roscpp nodelet std_msgs geometry_msgs sensor_msgs visualization_msgs message_runtime
  DEPENDS EIGEN3 PCL)

# ---- ROS-free core ---------------------------------------------------------------------------
add_library(ogr3mot_core
  src/assignment_search.cpp
  src/box.cpp
  src/classifier_factory.cpp
  src/detection_validator.cpp
  src/duplicate_suppressor.cpp
  src/frame_budget.cpp
  src/frame_index.cpp
  src/frame_window.cpp
  src/graph_builder.cpp
  src/heuristic_classifier.cpp
  src/kalman_bank.cpp
  src/log_sink.cpp
  src/object_class.cpp
  src/oracle_classifier.cpp
  src/pipeline_config.cpp
  src/sequence_io.cpp
  src/track_record.cpp
  src/track_updater.cpp
  src/tracker.cpp
  src/tracking_graph.cpp
  src/training_graphs.cpp
  src/tracking_results_reader.cpp
  src/tracking_results_writer.cpp)
target_include_directories(ogr3mot_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  ${EIGEN3_INCLUDE_DIR} ${PCL_INCLUDE_DIRS})
target_link_libraries(ogr3mot_core PUBLIC ${PCL_LIBRARIES} nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp)
target_compile_options(ogr3mot_core PRIVATE -Wall -Wextra)

# ---- libtorch boundary (the only code that sees torch) ----------------------------------------
add_library(ogr3mot_torch
  src/nmp_classifier.cpp
  src/pipeline_classifier.cpp
  src/torch_model.cpp)
target_link_libraries(ogr3mot_torch PUBLIC ogr3mot_core ${TORCH_LIBRARIES})
target_compile_options(ogr3mot_torch PRIVATE -Wall -Wextra)
if(OGR3MOT_WITH_CUDA)
  target_compile_definitions(ogr3mot_torch PUBLIC OGR3MOT_WITH_CUDA)
  # An --as-needed linker drops libtorch_cuda (nothing references it directly), and then
  # torch::cuda::is_available() is false at run time.
  target_link_options(ogr3mot_torch PUBLIC "LINKER:--no-as-needed")
endif()

# ---- Python bindings (training uses the deployment graph builder) ----------------------------
find_package(Python3 COMPONENTS Interpreter Development REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(ogr3mot_py src/python_bindings.cpp)
target_link_libraries(ogr3mot_py PRIVATE ogr3mot_torch)
set_target_properties(ogr3mot_py PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION})
install(TARGETS ogr3mot_py LIBRARY DESTINATION ${CATKIN_GLOBAL_PYTHON_DESTINATION})

# ---- bird's-eye views (OpenCV), for the BevImageNodelet and ogr3mot_bev -----------------------
add_library(ogr3mot_bev src/bev_renderer.cpp)
target_link_libraries(ogr3mot_bev PUBLIC ogr3mot_core ${OpenCV_LIBS})
target_include_directories(ogr3mot_bev PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(ogr3mot_bev PRIVATE -Wall -Wextra)

# ---- offline CLIs ---------------------------------------------------------------------------
add_executable(ogr3mot_track src/ogr3mot_track_main.cpp)
target_link_libraries(ogr3mot_track ogr3mot_torch Threads::Threads)
target_compile_options(ogr3mot_track PRIVATE -Wall -Wextra)
target_include_directories(ogr3mot_track PRIVATE src)
add_executable(ogr3mot_bev_tool src/ogr3mot_bev_main.cpp)
set_target_properties(ogr3mot_bev_tool PROPERTIES OUTPUT_NAME ogr3mot_bev)
target_link_libraries(ogr3mot_bev_tool ogr3mot_bev)
target_include_directories(ogr3mot_bev_tool PRIVATE src)
target_compile_options(ogr3mot_bev_tool PRIVATE -Wall -Wextra)

# ---- ROS layer ------------------------------------------------------------------------------
add_library(ogr3mot_nodelets
  nodelets/bev_image.cpp
  nodelets/bev_image_nodelet.cpp
  nodelets/detection_filter.cpp
  nodelets/detection_filter_nodelet.cpp
  nodelets/marker_nodelet.cpp
  nodelets/message_conversions.cpp
  nodelets/track_markers.cpp
  nodelets/tracker_nodelet.cpp
  nodelets/tracker_ros.cpp)
target_include_directories(ogr3mot_nodelets PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(ogr3mot_nodelets ogr3mot_torch ogr3mot_bev ${catkin_LIBRARIES} Threads::Threads)
add_dependencies(ogr3mot_nodelets ${PROJECT_NAME}_generate_messages_cpp)
target_compile_options(ogr3mot_nodelets PRIVATE -Wall -Wextra)

add_executable(ogr3mot_tracker_node nodelets/tracker_node.cpp)
target_link_libraries(ogr3mot_tracker_node ogr3mot_nodelets)

# ---- install ---------------------------------------------------------------------------------
install(TARGETS ogr3mot_core ogr3mot_torch ogr3mot_bev ogr3mot_nodelets ogr3mot_track ogr3mot_bev_tool
  ogr3mot_tracker_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/ogr3mot/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch config rviz models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# ---- tests -----------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  add_subdirectory(test)
endif()
