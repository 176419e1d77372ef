#pragma once
// A method of negrasp-eval is a steering mode with optional knobs ("full", "full@N=32",
// "full@w=8;eta=0.3", "full@R=5+15", "full@margin=5"), and its predictions live in one file
// per method and run seed under <out>/predictions/.

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "negrasp/v1/gateway.pb.h"

namespace negrasp::eval {

// The steering config of `method`: mode single|bon|cfg|smc|full, then '@' and knobs joined by
// ';': N, S, w, eta, lambda, margin, gate, tau, delta (mm), window (lo+hi steps), R (steps
// joined by +, or none), refine (on|off), refine_steps, refine_k. INVALID_ARGUMENT naming the
// method or knob when one is unknown or malformed.
absl::StatusOr<v1::SteeringConfig> MethodConfig(absl::string_view method);

// `method` with '@', '=', ';' and '+' replaced by '_', for file names and request ids.
std::string MethodFileName(absl::string_view method);

// <out_dir>/predictions/<method>.jsonl for run seed 1, <method>.seed<k>.jsonl for seed k.
std::string PredictionFile(const std::string& out_dir, absl::string_view method, int seed);

}  // namespace negrasp::eval
