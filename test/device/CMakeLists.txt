# The GPU machine's checks of ogr3mot's libtorch boundary (TorchModel, NmpClassifier), built by
# the top-level CMakeLists.txt without ROS or PCL: they prove that the CUDA-only code compiles and
# runs there, and that the C++ classifier gives the Python model's scores on CUDA
# (nmp_parity_check).
#   cmake -S . -B build/device -DOGR3MOT_WITH_ROS=OFF -DOGR3MOT_DEVICE_CHECKS=ON -DBUILD_TESTING=OFF \
#       -DCMAKE_PREFIX_PATH=$(python3 -c 'import torch;print(torch.utils.cmake_prefix_path)')
#   cmake --build build/device --target torch_model_check nmp_parity_check
foreach(program torch_model_check nmp_parity_check)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} ogr3mot_torch ${TORCH_LIBRARIES})
endforeach()
