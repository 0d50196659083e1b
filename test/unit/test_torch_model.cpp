#include <ATen/Parallel.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "ogr3mot/torch_model.h"

using ogr3mot::ComputeDevice;
using ogr3mot::TorchModel;

namespace {
const std::string kModelPath = std::string(OGR3MOT_TEST_BINARY_DIR) + "/segment_sum.pt";
const std::string kExpectedPath =
    std::string(OGR3MOT_TEST_BINARY_DIR) + "/segment_sum_expected.json";

class RecordingSink : public ogr3mot::LogSink {
 public:
  void log(ogr3mot::LogLevel level, const std::string& message) override {
    if (level == ogr3mot::LogLevel::kWarn) warnings.push_back(message);
  }
  std::vector<std::string> warnings;
};

nlohmann::json readExpected() {
  std::ifstream in(kExpectedPath);
  return nlohmann::json::parse(in);
}

torch::Tensor tensorFromRows(const nlohmann::json& rows) {
  const auto n = static_cast<int64_t>(rows.size());
  const auto m = static_cast<int64_t>(rows[0].size());
  torch::Tensor t = torch::empty({n, m});
  for (int64_t i = 0; i < n; ++i)
    for (int64_t j = 0; j < m; ++j) t[i][j] = rows[i][j].get<float>();
  return t;
}
// The fixture's forward inputs: rows, their segment ids and the number of segments.
std::vector<c10::IValue> fixtureInputs(const nlohmann::json& expected) {
  return {tensorFromRows(expected["values"]),
          torch::tensor(expected["segment"].get<std::vector<int64_t>>(), torch::kLong),
          expected["num_segments"].get<int64_t>()};
}
}  // namespace

// The same TorchScript (index_add_ on a variable number of rows) gives the same numbers in C++ as
// in the Python that scripted it, and as a reference computed here from the module's own weights.
TEST(TorchModel, ScriptedIndexAddModuleMatchesPythonAndReference) {
  RecordingSink sink;
  TorchModel model(kModelPath, ComputeDevice::kCpu, sink);
  EXPECT_EQ(model.deviceDescription(), "cpu");

  const nlohmann::json expected = readExpected();
  const torch::Tensor values = tensorFromRows(expected["values"]);
  const auto segment_list = expected["segment"].get<std::vector<int64_t>>();
  const torch::Tensor segment = torch::tensor(segment_list, torch::kLong);
  const int64_t num_segments = expected["num_segments"].get<int64_t>();

  const torch::Tensor output = model.forward({values, segment, num_segments}).toTensor();
  const torch::Tensor python_output = tensorFromRows(expected["output"]);
  ASSERT_EQ(output.sizes(), python_output.sizes());
  EXPECT_TRUE(torch::allclose(output, python_output, 1e-6, 1e-6));

  const torch::Tensor weight = model.module().attr("linear").toModule().attr("weight").toTensor();
  const torch::Tensor bias = model.module().attr("linear").toModule().attr("bias").toTensor();
  torch::Tensor reference = torch::zeros({num_segments, weight.size(0)});
  for (std::size_t row = 0; row < segment_list.size(); ++row) {
    const auto i = static_cast<int64_t>(row);
    reference[segment_list[row]] += torch::relu(torch::matmul(weight, values[i]) + bias);
  }
  EXPECT_TRUE(torch::allclose(output, reference, 1e-5, 1e-6));
  EXPECT_TRUE(torch::all(output[3] == 0).item<bool>());  // an empty segment sums to zero
}

// Optimised for inference on the CPU, the module folds its weights into the graph (no parameters
// left to read) and still gives the same numbers, on the real rows and on an empty segment.
TEST(TorchModel, OptimisedForInferenceGivesTheSameOutput) {
  RecordingSink sink;
  TorchModel model(kModelPath, ComputeDevice::kCpu, sink);
  const std::vector<c10::IValue> inputs = fixtureInputs(readExpected());
  const torch::Tensor before = model.forward(inputs).toTensor();
  ASSERT_GT(model.module().parameters().size(), 0u);

  model.optimiseForInference();
  EXPECT_EQ(model.module().parameters().size(), 0u);
  const torch::Tensor after = model.forward(inputs).toTensor();
  ASSERT_EQ(after.sizes(), before.sizes());
  EXPECT_TRUE(torch::allclose(after, before, 1e-6, 1e-6));
  EXPECT_TRUE(torch::all(after[3] == 0).item<bool>());
}

TEST(TorchModel, MissingFileGivesAClearError) {
  RecordingSink sink;
  try {
    TorchModel model("/nonexistent/model.pt", ComputeDevice::kCpu, sink);
    FAIL() << "expected ModelLoadError";
  } catch (const ogr3mot::ModelLoadError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/model.pt"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("does not exist"), std::string::npos);
  }
}

TEST(TorchModel, BrokenFileGivesAClearError) {
  const std::string path = std::string(OGR3MOT_TEST_BINARY_DIR) + "/broken_model.pt";
  std::ofstream(path) << "this is not a TorchScript archive";
  RecordingSink sink;
  try {
    TorchModel model(path, ComputeDevice::kCpu, sink);
    FAIL() << "expected ModelLoadError";
  } catch (const ogr3mot::ModelLoadError& error) {
    EXPECT_NE(std::string(error.what()).find("not a loadable TorchScript"), std::string::npos);
  }
  std::remove(path.c_str());
}

TEST(TorchModel, CudaRequestFallsBackToCpuWithAWarningWhenUnavailable) {
  RecordingSink sink;
  TorchModel model(kModelPath, ComputeDevice::kCuda, sink);
  if (TorchModel::cudaAvailable()) {
    EXPECT_TRUE(model.onCuda());
    EXPECT_TRUE(sink.warnings.empty());
  } else {
    EXPECT_FALSE(model.onCuda());
    ASSERT_EQ(sink.warnings.size(), 1u);
    EXPECT_NE(sink.warnings[0].find("running the model on the CPU"), std::string::npos);
  }
}

TEST(TorchModel, CpuThreadsAreSetForTheModelsProducts) {
  RecordingSink sink;
  {
    TorchModel model(kModelPath, ComputeDevice::kCpu, sink, 2);
    EXPECT_EQ(at::get_num_threads(), 2);
  }
  TorchModel model(kModelPath, ComputeDevice::kCpu, sink);
  EXPECT_EQ(at::get_num_threads(), 1);
}

TEST(TorchModel, DeviceNamesParse) {
  EXPECT_EQ(ogr3mot::computeDeviceFromName("cpu"), ComputeDevice::kCpu);
  EXPECT_EQ(ogr3mot::computeDeviceFromName("cuda"), ComputeDevice::kCuda);
  EXPECT_THROW(ogr3mot::computeDeviceFromName("gpu"), std::invalid_argument);
}
