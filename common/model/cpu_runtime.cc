#include "common/model/cpu_runtime.h"

#include <ATen/Parallel.h>
#include <malloc.h>

#include <algorithm>

namespace negrasp::model {

void ConfigureCpuRuntime(int intra_op_threads) {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  at::set_num_threads(std::max(1, intra_op_threads));
}

void UseConfiguredThreads() { at::init_num_threads(); }

}  // namespace negrasp::model
