# Builds the libtorch boundary of ogr3mot alone (TorchModel, NmpClassifier), for a machine with a
# CUDA libtorch but no ROS or PCL (the GPU device): proves that the CUDA-only code compiles and runs
# there, and that the C++ classifier gives the Python model's scores on CUDA (nmp_parity_check).
#   cmake -S test/device -B build/device -DCMAKE_PREFIX_PATH=$(python3 -c 'import torch;print(torch.utils.cmake_prefix_path)')
cmake_minimum_required(VERSION 3.16)
project(ogr3mot_torch_device_check LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Torch REQUIRED)
set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
add_executable(torch_model_check torch_model_check.cpp ${ROOT}/src/torch_model.cpp ${ROOT}/src/log_sink.cpp)
add_executable(nmp_parity_check nmp_parity_check.cpp ${ROOT}/src/nmp_classifier.cpp ${ROOT}/src/torch_model.cpp
               ${ROOT}/src/log_sink.cpp ${ROOT}/src/object_class.cpp ${ROOT}/src/tracking_graph.cpp)
foreach(program torch_model_check nmp_parity_check)
  target_include_directories(${program} PRIVATE ${ROOT}/include)
  target_link_libraries(${program} ${TORCH_LIBRARIES})
  if(TARGET torch_cuda OR TORCH_CUDA_LIBRARIES)
    target_compile_definitions(${program} PRIVATE OGR3MOT_WITH_CUDA)
    target_link_options(${program} PRIVATE "LINKER:--no-as-needed")
  endif()
endforeach()
