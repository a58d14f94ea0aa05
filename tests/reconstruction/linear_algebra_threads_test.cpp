// The BLAS thread policy (linear_algebra_threads.hpp): OpenBLAS takes the count when it is the
// process's BLAS, and any other BLAS is left alone. The second case runs this executable again
// on Debian's reference BLAS (LD_LIBRARY_PATH ahead of the alternatives' OpenBLAS).
#include "tactex/estimation/linear_algebra_threads.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace tactex::estimation {
namespace {

using GetThreads = int (*)();
using Dot = double (*)(const int*, const double*, const int*, const double*, const int*);

constexpr const char* kChildVariable = "TACTEX_REFERENCE_BLAS_CHILD";

GetThreads openBlasThreadCount() {
  return reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
}

// The environment variable's value, restored when this goes out of scope.
class SavedVariable {
 public:
  explicit SavedVariable(const char* name) : name_(name) {
    if (const char* value = std::getenv(name)) value_ = value;
  }
  ~SavedVariable() {
    if (value_) {
      setenv(name_, value_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  SavedVariable(const SavedVariable&) = delete;
  SavedVariable& operator=(const SavedVariable&) = delete;

 private:
  const char* name_;
  std::optional<std::string> value_;
};

TEST(LinearAlgebraThreads, OpenBlasTakesTheCount) {
  const GetThreads threads = openBlasThreadCount();
  if (threads == nullptr) GTEST_SKIP() << "the BLAS of this process is not OpenBLAS";
  const int before = threads();
  EXPECT_TRUE(setLinearAlgebraThreads(2));
  EXPECT_EQ(threads(), 2);
  EXPECT_TRUE(setLinearAlgebraThreads(1));
  EXPECT_EQ(threads(), 1);
  EXPECT_EQ(linearAlgebraThreads(), 1);
  setLinearAlgebraThreads(before);
}

TEST(LinearAlgebraThreads, ThePolicyIsOneThreadPerWorkerUnlessTheEnvironmentSaysOtherwise) {
  const GetThreads threads = openBlasThreadCount();
  if (threads == nullptr) GTEST_SKIP() << "the BLAS of this process is not OpenBLAS";
  const int before = threads();
  const SavedVariable saved("OPENBLAS_NUM_THREADS");
  unsetenv("OPENBLAS_NUM_THREADS");
  setLinearAlgebraThreads(2);
  EXPECT_EQ(useLinearAlgebraThreadPolicy(), kLinearAlgebraThreadsPerWorker);
  EXPECT_EQ(threads(), kLinearAlgebraThreadsPerWorker);
  // A user's OPENBLAS_NUM_THREADS (read by OpenBLAS at start-up) stands.
  setenv("OPENBLAS_NUM_THREADS", "2", 1);
  setLinearAlgebraThreads(2);
  EXPECT_EQ(useLinearAlgebraThreadPolicy(), 2);
  setLinearAlgebraThreads(before);
}

TEST(LinearAlgebraThreads, RefusesFewerThanOneThread) {
  try {
    setLinearAlgebraThreads(0);
    FAIL() << "0 threads were accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "setLinearAlgebraThreads: threads = 0, expected >= 1");
  }
}

// Runs in the child process started below, on the reference BLAS.
TEST(LinearAlgebraThreads, ChildOnTheReferenceBlas) {
  if (std::getenv(kChildVariable) == nullptr) {
    GTEST_SKIP() << "run by HarmlessWhenTheBlasIsNotOpenBlas";
  }
  ASSERT_EQ(openBlasThreadCount(), nullptr) << "OpenBLAS is loaded after all";
  EXPECT_FALSE(setLinearAlgebraThreads(2));
  EXPECT_EQ(linearAlgebraThreads(), 0);
  EXPECT_EQ(useLinearAlgebraThreadPolicy(), 0);
  // The BLAS itself still computes.
  const auto dot = reinterpret_cast<Dot>(dlsym(RTLD_DEFAULT, "ddot_"));
  ASSERT_NE(dot, nullptr);
  const std::array<double, 3> x{1.0, 2.0, 3.0}, y{4.0, 5.0, 6.0};
  const int n = 3, step = 1;
  EXPECT_EQ(dot(&n, x.data(), &step, y.data(), &step), 32.0);
}

TEST(LinearAlgebraThreads, HarmlessWhenTheBlasIsNotOpenBlas) {
  // Debian keeps the reference BLAS and LAPACK beside the directory libblas.so.3 resolves from.
  Dl_info info{};
  void* dot = dlsym(RTLD_DEFAULT, "ddot_");
  if (dot == nullptr || dladdr(dot, &info) == 0 || info.dli_fname == nullptr) {
    GTEST_SKIP() << "no BLAS found in this process";
  }
  std::filesystem::path directory = std::filesystem::path(info.dli_fname).parent_path();
  if (directory.filename() == "openblas-pthread" || directory.filename() == "openblas-openmp") {
    directory = directory.parent_path();
  }
  const std::filesystem::path blas = directory / "blas";
  const std::filesystem::path lapack = directory / "lapack";
  if (!std::filesystem::exists(blas / "libblas.so.3") ||
      !std::filesystem::exists(lapack / "liblapack.so.3")) {
    GTEST_SKIP() << "Debian's reference BLAS and LAPACK are not installed beside " << directory;
  }
  const std::string command = std::string(kChildVariable) + "=1 LD_LIBRARY_PATH='" + blas.string() +
                              ":" + lapack.string() + "' '" +
                              std::filesystem::read_symlink("/proc/self/exe").string() +
                              "' --gtest_filter=LinearAlgebraThreads.ChildOnTheReferenceBlas 2>&1";
  FILE* child = popen(command.c_str(), "r");
  ASSERT_NE(child, nullptr);
  std::string output;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), child) != nullptr)
    output += buffer.data();
  const int status = pclose(child);
  EXPECT_EQ(status, 0) << output;
  EXPECT_NE(output.find("[  PASSED  ] 1 test"), std::string::npos) << output;
}

}  // namespace
}  // namespace tactex::estimation
