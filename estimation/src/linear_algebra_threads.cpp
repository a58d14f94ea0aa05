#include "tactex/estimation/linear_algebra_threads.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace tactex::estimation {
namespace {

using SetThreads = void (*)(int);
using GetThreads = int (*)();

// OpenBLAS's entry points among the loaded libraries, or null (another BLAS).
void* openBlasSymbol(const char* name) {
  return dlsym(RTLD_DEFAULT, name);
}

}  // namespace

bool setLinearAlgebraThreads(int threads) {
  if (threads < 1) {
    throw std::invalid_argument("setLinearAlgebraThreads: threads = " + std::to_string(threads) +
                                ", expected >= 1");
  }
  void* symbol = openBlasSymbol("openblas_set_num_threads");
  if (symbol == nullptr) return false;
  reinterpret_cast<SetThreads>(symbol)(threads);
  return true;
}

int linearAlgebraThreads() {
  void* symbol = openBlasSymbol("openblas_get_num_threads");
  return symbol == nullptr ? 0 : reinterpret_cast<GetThreads>(symbol)();
}

int useLinearAlgebraThreadPolicy() {
  if (std::getenv("OPENBLAS_NUM_THREADS") == nullptr) {
    setLinearAlgebraThreads(kLinearAlgebraThreadsPerWorker);
  }
  return linearAlgebraThreads();
}

}  // namespace tactex::estimation
