#pragma once
// Process-wide CPU settings for libtorch work (services, trainer, tools, benchmarks): call once
// at the top of main, before any tensor is made.
//
//   model::ConfigureCpuRuntime(absl::GetFlag(FLAGS_intra_op_threads));
//
// 1. glibc malloc. By default glibc serves blocks above its (dynamic) mmap threshold with mmap
//    and returns freed heap tops to the kernel past a 128 KiB trim threshold, so every forward
//    pass re-faults the pages of its activations. A server that runs the same shapes again and
//    again should keep them: blocks up to 256 MiB come from the heap and up to 512 MiB of free
//    heap is kept. Measured with model_bench on 1 thread (small preset): DiT forward at batch
//    32, 21.6 → 13.4 ms; geometry encoder, 13.9 → 5.5 ms.
// 2. libtorch's intra-op thread count, for this thread. Threads created later (gRPC's) start
//    with OpenMP's default team; they call UseConfiguredThreads() before their torch work.

namespace negrasp::model {

void ConfigureCpuRuntime(int intra_op_threads);

// Gives the calling thread the intra-op thread count set by ConfigureCpuRuntime.
void UseConfiguredThreads();

}  // namespace negrasp::model
