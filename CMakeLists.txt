cmake_minimum_required(VERSION 3.16)
project(ogr3mot LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# ---- components -------------------------------------------------------------------------------
# catkin_make builds everything (OGR3MOT_WITH_ROS, the default). Plain CMake without ROS:
#   cmake -S . -B build -DOGR3MOT_WITH_ROS=OFF [-DTorch_DIR=...]
# builds the core, the torch classifier and the CLIs, each optional component only where its
# dependency is found; a summary line says what was built and why (docs/architecture.md).
option(OGR3MOT_WITH_ROS "the ROS 1 layer (messages, nodelets, rostests) through catkin" ON)
option(OGR3MOT_DEVICE_CHECKS "the GPU machine's checks of the torch classifier (test/device)" OFF)
option(OGR3MOT_FUZZ "the libFuzzer harnesses (clang; test/fuzz, scripts/fuzz.sh)" OFF)
set(OGR3MOT_COMPONENTS "")
# OGR3MOT_WITH_<name>: ON when every variable named after `what` is true (its dependencies
# found), unless the cache option turns it off.
macro(ogr3mot_component name what)
  option(OGR3MOT_WITH_${name} "${what}, where its dependencies are found" ON)
  set(ogr3mot_reason "built")
  if(NOT OGR3MOT_WITH_${name})
    set(ogr3mot_reason "turned off")
  else()
    foreach(ogr3mot_needed ${ARGN})
      if(NOT ${ogr3mot_needed})
        set(OGR3MOT_WITH_${name} OFF)
        set(ogr3mot_reason "needs ${ogr3mot_needed}")
      endif()
    endforeach()
  endif()
  list(APPEND OGR3MOT_COMPONENTS "${name}: ${OGR3MOT_WITH_${name}} (${ogr3mot_reason})")
endmacro()

if(OGR3MOT_WITH_ROS)
  find_package(catkin REQUIRED COMPONENTS
    roscpp nodelet pluginlib std_msgs geometry_msgs visualization_msgs diagnostic_updater
    message_filters std_srvs tf2 tf2_ros tf2_eigen roslib message_generation cv_bridge sensor_msgs
    dynamic_reconfigure)
endif()
find_package(Eigen3 QUIET)
find_package(PCL QUIET COMPONENTS common kdtree search)
find_package(nlohmann_json 3 QUIET)
find_package(yaml-cpp QUIET)
# The graph builder compiles FLANN's header-only KD-tree into the core, and those headers call
# LZ4 (PCL links it only through FLANN's pkg-config file, which not every machine has).
find_library(OGR3MOT_LZ4_LIBRARY NAMES lz4)
find_package(Threads REQUIRED)
# Debian's libtorch-dev by default; any other libtorch through -DTorch_DIR=<prefix>/share/cmake/Torch.
find_package(Torch QUIET)
find_package(OpenSSL QUIET COMPONENTS Crypto)  # the model weights digest (SHA-256)
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs videoio)
find_package(Python3 QUIET COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG QUIET)

ogr3mot_component(CORE "the tracker core and the offline CLI (Eigen, PCL, LZ4, yaml-cpp, nlohmann_json)"
                  Eigen3_FOUND PCL_FOUND nlohmann_json_FOUND yaml-cpp_FOUND OGR3MOT_LZ4_LIBRARY)
ogr3mot_component(TORCH "the NMP classifier (libtorch, OpenSSL's libcrypto)" Torch_FOUND OPENSSL_FOUND)
ogr3mot_component(BEV "bird's-eye views (OpenCV)" OGR3MOT_WITH_CORE OpenCV_FOUND)
ogr3mot_component(PYTHON "the Python bindings used by training (pybind11)"
                  OGR3MOT_WITH_CORE OGR3MOT_WITH_TORCH pybind11_FOUND)
# Input adapters of other perception stacks' messages: each is built where its package is found.
if(OGR3MOT_WITH_ROS)
  find_package(vision_msgs QUIET)
  find_package(jsk_recognition_msgs QUIET)
  find_package(autoware_msgs QUIET)
endif()
ogr3mot_component(VISION_MSGS "the vision_msgs/Detection3DArray adapter nodelet (vision_msgs 0.0.x)"
                  OGR3MOT_WITH_ROS vision_msgs_FOUND)
ogr3mot_component(JSK "the jsk_recognition_msgs/BoundingBoxArray adapter nodelets (in and out)"
                  OGR3MOT_WITH_ROS jsk_recognition_msgs_FOUND)
ogr3mot_component(AUTOWARE "the autoware_msgs/DetectedObjectArray adapter nodelets (Autoware.AI 1.14, in and out)"
                  OGR3MOT_WITH_ROS autoware_msgs_FOUND)
set(OGR3MOT_WITH_CUDA OFF)
if(OGR3MOT_WITH_TORCH AND (TARGET torch_cuda OR TORCH_CUDA_LIBRARIES))
  set(OGR3MOT_WITH_CUDA ON)
endif()
list(APPEND OGR3MOT_COMPONENTS "CUDA: ${OGR3MOT_WITH_CUDA} (from the libtorch found)")
if(OGR3MOT_WITH_ROS AND NOT (OGR3MOT_WITH_CORE AND OGR3MOT_WITH_BEV))
  message(FATAL_ERROR "ogr3mot: the ROS layer needs the core and OpenCV: ${OGR3MOT_COMPONENTS}")
endif()
list(APPEND OGR3MOT_COMPONENTS "ROS: ${OGR3MOT_WITH_ROS}")
string(REPLACE ";" "; " ogr3mot_summary "${OGR3MOT_COMPONENTS}")
message(STATUS "ogr3mot components: ${ogr3mot_summary}")
if(OGR3MOT_WITH_TORCH)
  message(STATUS "ogr3mot: libtorch ${Torch_VERSION} from ${Torch_DIR}")
endif()

if(OGR3MOT_WITH_ROS)
  # The Python tools package (setup.py): on the devel and install spaces' PYTHONPATH.
  catkin_python_setup()
  add_message_files(FILES
    Detection3D.msg
    Detection3DArray.msg
    Track3D.msg
    Track3DArray.msg)
  generate_messages(DEPENDENCIES std_msgs geometry_msgs)
  generate_dynamic_reconfigure_options(cfg/TrackerTuning.cfg)
  catkin_package(
    INCLUDE_DIRS include
    LIBRARIES ogr3mot_base ogr3mot_core ogr3mot_torch ogr3mot_pipeline ogr3mot_bev
    CATKIN_DEPENDS roscpp nodelet std_msgs geometry_msgs sensor_msgs visualization_msgs message_runtime
                   dynamic_reconfigure
    DEPENDS EIGEN3 PCL)
  set(OGR3MOT_LIB_DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  set(OGR3MOT_BIN_DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  set(OGR3MOT_INCLUDE_DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
  set(OGR3MOT_SHARE_DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
  set(OGR3MOT_PYTHON_OUTPUT ${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION})
  set(OGR3MOT_PYTHON_DESTINATION ${CATKIN_GLOBAL_PYTHON_DESTINATION})
else()
  include(GNUInstallDirs)
  set(OGR3MOT_LIB_DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set(OGR3MOT_BIN_DESTINATION ${CMAKE_INSTALL_BINDIR})
  set(OGR3MOT_INCLUDE_DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ogr3mot)
  set(OGR3MOT_SHARE_DESTINATION ${CMAKE_INSTALL_DATADIR}/ogr3mot)
  set(OGR3MOT_PYTHON_OUTPUT ${CMAKE_BINARY_DIR}/python)
  set(OGR3MOT_PYTHON_DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
endif()
set(ogr3mot_installed "")

# ---- graph types, logging, device names: what every other target shares (no dependencies) ---
add_library(ogr3mot_base
  src/compute_device.cpp
  src/log_sink.cpp
  src/graph_padding.cpp
  src/object_class.cpp
  src/tracking_graph.cpp)
target_include_directories(ogr3mot_base PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_options(ogr3mot_base PRIVATE -Wall -Wextra)
list(APPEND ogr3mot_installed ogr3mot_base)

# ---- ROS-free core ---------------------------------------------------------------------------
if(OGR3MOT_WITH_CORE)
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
    src/id_continuity.cpp
    src/kalman_bank.cpp
    src/oracle_classifier.cpp
    src/pipeline_config.cpp
    src/residual_tracks.cpp
    src/sequence_io.cpp
    src/track_record.cpp
    src/track_updater.cpp
    src/tracker.cpp
    src/training_graphs.cpp
    src/tracking_results_reader.cpp
    src/tracking_results_writer.cpp)
  # Public headers need Eigen; PCL, yaml-cpp and the JSON library stay inside the implementation.
  target_include_directories(ogr3mot_core PUBLIC ${EIGEN3_INCLUDE_DIR} PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(ogr3mot_core PUBLIC ogr3mot_base
    PRIVATE ${PCL_LIBRARIES} ${OGR3MOT_LZ4_LIBRARY} yaml-cpp nlohmann_json::nlohmann_json)
  target_compile_options(ogr3mot_core PRIVATE -Wall -Wextra)
  list(APPEND ogr3mot_installed ogr3mot_core)
endif()

# ---- libtorch boundary (the only code that sees torch; needs no PCL) --------------------------
if(OGR3MOT_WITH_TORCH)
  add_library(ogr3mot_torch
    src/model_io.cpp
    src/nmp_classifier.cpp
    src/torch_model.cpp)
  target_link_libraries(ogr3mot_torch PUBLIC ogr3mot_base PRIVATE ${TORCH_LIBRARIES} OpenSSL::Crypto)
  target_compile_options(ogr3mot_torch PRIVATE -Wall -Wextra)
  if(OGR3MOT_WITH_CUDA)
    target_sources(ogr3mot_torch PRIVATE src/cuda_graph_runner.cpp)
    target_compile_definitions(ogr3mot_torch PRIVATE OGR3MOT_WITH_CUDA)
    # An --as-needed linker drops libtorch_cuda (nothing references it directly), and then
    # torch::cuda::is_available() is false at run time.
    target_link_options(ogr3mot_torch PUBLIC "LINKER:--no-as-needed")
  endif()
  list(APPEND ogr3mot_installed ogr3mot_torch)
  if(OGR3MOT_DEVICE_CHECKS)
    add_subdirectory(test/device)
  endif()
endif()

if(OGR3MOT_WITH_CORE)
  # Every classifier a config can name; "nmp" only where the torch classifier is built.
  add_library(ogr3mot_pipeline src/pipeline_classifier.cpp)
  target_link_libraries(ogr3mot_pipeline PUBLIC ogr3mot_core)
  if(OGR3MOT_WITH_TORCH)
    target_link_libraries(ogr3mot_pipeline PRIVATE ogr3mot_torch)
    target_compile_definitions(ogr3mot_pipeline PRIVATE OGR3MOT_WITH_TORCH)
  endif()
  target_compile_options(ogr3mot_pipeline PRIVATE -Wall -Wextra)

  add_executable(ogr3mot_track src/ogr3mot_track_main.cpp)
  target_link_libraries(ogr3mot_track ogr3mot_pipeline nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_options(ogr3mot_track PRIVATE -Wall -Wextra)
  target_include_directories(ogr3mot_track PRIVATE src)
  list(APPEND ogr3mot_installed ogr3mot_pipeline ogr3mot_track)
  if(OGR3MOT_FUZZ)
    add_subdirectory(test/fuzz)
  endif()
endif()

# ---- Python bindings (training uses the deployment graph builder) ----------------------------
if(OGR3MOT_WITH_PYTHON)
  pybind11_add_module(ogr3mot_py src/python_bindings.cpp)
  target_link_libraries(ogr3mot_py PRIVATE ogr3mot_pipeline ogr3mot_torch)
  set_target_properties(ogr3mot_py PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${OGR3MOT_PYTHON_OUTPUT})
  install(TARGETS ogr3mot_py LIBRARY DESTINATION ${OGR3MOT_PYTHON_DESTINATION})
endif()

# ---- bird's-eye views (OpenCV), for the BevImageNodelet and ogr3mot_bev -----------------------
if(OGR3MOT_WITH_BEV)
  add_library(ogr3mot_bev src/bev_renderer.cpp)
  target_link_libraries(ogr3mot_bev PUBLIC ogr3mot_core ${OpenCV_LIBS})
  target_include_directories(ogr3mot_bev PUBLIC ${OpenCV_INCLUDE_DIRS})
  target_compile_options(ogr3mot_bev PRIVATE -Wall -Wextra)
  add_executable(ogr3mot_bev_tool src/ogr3mot_bev_main.cpp)
  set_target_properties(ogr3mot_bev_tool PROPERTIES OUTPUT_NAME ogr3mot_bev)
  target_link_libraries(ogr3mot_bev_tool ogr3mot_bev)
  target_include_directories(ogr3mot_bev_tool PRIVATE src)
  target_compile_options(ogr3mot_bev_tool PRIVATE -Wall -Wextra)
  list(APPEND ogr3mot_installed ogr3mot_bev ogr3mot_bev_tool)
endif()

# ---- ROS layer ------------------------------------------------------------------------------
if(OGR3MOT_WITH_ROS)
  add_library(ogr3mot_nodelets
    nodelets/bev_image.cpp
    nodelets/bev_image_nodelet.cpp
    nodelets/detection_filter.cpp
    nodelets/adapter_counts.cpp
    nodelets/detection_filter_nodelet.cpp
    nodelets/label_map.cpp
    nodelets/marker_nodelet.cpp
    nodelets/message_conversions.cpp
    nodelets/track_markers.cpp
    nodelets/tracker_nodelet.cpp
    nodelets/tracker_ros.cpp)
  target_include_directories(ogr3mot_nodelets PUBLIC ${catkin_INCLUDE_DIRS})
  target_link_libraries(ogr3mot_nodelets ogr3mot_pipeline ogr3mot_bev ${catkin_LIBRARIES}
    yaml-cpp Threads::Threads)
  add_dependencies(ogr3mot_nodelets ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
  target_compile_options(ogr3mot_nodelets PRIVATE -Wall -Wextra)

  # An adapter library per optional message package (nodelet_plugins.xml names each library).
  function(ogr3mot_adapter_library target package)
    add_library(${target} ${ARGN})
    target_include_directories(${target} PRIVATE ${${package}_INCLUDE_DIRS})
    target_link_libraries(${target} ogr3mot_nodelets ${${package}_LIBRARIES})
    add_dependencies(${target} ${${package}_EXPORTED_TARGETS})
    target_compile_options(${target} PRIVATE -Wall -Wextra)
  endfunction()
  if(OGR3MOT_WITH_VISION_MSGS)
    ogr3mot_adapter_library(ogr3mot_vision_msgs_adapter vision_msgs
      nodelets/vision_msgs_converter.cpp nodelets/vision_msgs_nodelets.cpp)
    list(APPEND ogr3mot_installed ogr3mot_vision_msgs_adapter)
  endif()
  if(OGR3MOT_WITH_JSK)
    ogr3mot_adapter_library(ogr3mot_jsk_adapters jsk_recognition_msgs
      nodelets/jsk_boxes_converter.cpp nodelets/jsk_track_boxes.cpp nodelets/jsk_nodelets.cpp)
    list(APPEND ogr3mot_installed ogr3mot_jsk_adapters)
  endif()
  if(OGR3MOT_WITH_AUTOWARE)
    ogr3mot_adapter_library(ogr3mot_autoware_adapters autoware_msgs
      nodelets/autoware_objects_converter.cpp nodelets/autoware_track_objects.cpp
      nodelets/autoware_nodelets.cpp)
    list(APPEND ogr3mot_installed ogr3mot_autoware_adapters)
  endif()

  add_executable(ogr3mot_tracker_node nodelets/tracker_node.cpp)
  target_link_libraries(ogr3mot_tracker_node ogr3mot_nodelets)
  list(APPEND ogr3mot_installed ogr3mot_nodelets ogr3mot_tracker_node)
  install(FILES nodelet_plugins.xml DESTINATION ${OGR3MOT_SHARE_DESTINATION})
  install(DIRECTORY launch rviz DESTINATION ${OGR3MOT_SHARE_DESTINATION})
  # The user-facing scripts and the bag regression check (rosrun ogr3mot make_bag.py ...,
  # rostest ogr3mot bag_regression.test bag:=... from install/); they import ogr3mot_tools from
  # the install space's Python path (catkin_python_setup above).
  catkin_install_python(PROGRAMS scripts/make_bag.py scripts/play_sequence.py scripts/track_bag.py
    test/ros/bag_regression.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(FILES test/ros/bag_regression.test DESTINATION ${OGR3MOT_SHARE_DESTINATION}/test/ros)
endif()

# ---- install ---------------------------------------------------------------------------------
install(TARGETS ${ogr3mot_installed}
  ARCHIVE DESTINATION ${OGR3MOT_LIB_DESTINATION}
  LIBRARY DESTINATION ${OGR3MOT_LIB_DESTINATION}
  RUNTIME DESTINATION ${OGR3MOT_BIN_DESTINATION})
install(DIRECTORY include/ogr3mot/ DESTINATION ${OGR3MOT_INCLUDE_DESTINATION})
install(DIRECTORY config models DESTINATION ${OGR3MOT_SHARE_DESTINATION})

# ---- tests -----------------------------------------------------------------------------------
if(OGR3MOT_WITH_ROS)
  if(CATKIN_ENABLE_TESTING)
    add_subdirectory(test)
  endif()
else()
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(test)
  endif()
endif()
