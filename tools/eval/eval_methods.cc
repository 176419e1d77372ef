#include "tools/eval/eval_methods.h"

#include <filesystem>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"

namespace negrasp::eval {

absl::StatusOr<v1::SteeringConfig> MethodConfig(absl::string_view method) {
  v1::SteeringConfig c;
  std::vector<std::string> parts = absl::StrSplit(method, '@');
  const std::string& mode = parts[0];
  if (mode == "single")
    c.set_mode(v1::STEERING_MODE_SINGLE);
  else if (mode == "bon")
    c.set_mode(v1::STEERING_MODE_BON);
  else if (mode == "cfg")
    c.set_mode(v1::STEERING_MODE_CFG);
  else if (mode == "smc")
    c.set_mode(v1::STEERING_MODE_SMC);
  else if (mode == "full")
    c.set_mode(v1::STEERING_MODE_FULL);
  else
    return absl::InvalidArgumentError(absl::StrCat("unknown mode in method '", method, "'"));
  if (parts.size() > 1) {
    for (absl::string_view kv : absl::StrSplit(parts[1], ';')) {
      std::vector<std::string> p = absl::StrSplit(kv, '=');
      if (p.size() != 2) return absl::InvalidArgumentError(absl::StrCat("bad knob in ", method));
      double v = 0;
      if (p[0] == "R") {  // R=10+20, or R=none: no resampling event
        c.set_resample_set(true);
        if (p[1] == "none") continue;
        for (absl::string_view s : absl::StrSplit(p[1], '+')) {
          int step = 0;
          if (!absl::SimpleAtoi(s, &step)) return absl::InvalidArgumentError(method);
          c.add_resample_steps(step);
        }
        continue;
      }
      if (p[0] == "window") {  // window=lo+hi, steps
        std::vector<std::string> lohi = absl::StrSplit(p[1], '+');
        int lo = 0, hi = 0;
        if (lohi.size() != 2 || !absl::SimpleAtoi(lohi[0], &lo) ||
            !absl::SimpleAtoi(lohi[1], &hi)) {
          return absl::InvalidArgumentError(absl::StrCat("window must be lo+hi in ", method));
        }
        c.set_window_set(true);
        c.set_window_lo(lo);
        c.set_window_hi(hi);
        continue;
      }
      if (p[0] == "refine") {
        if (p[1] != "on" && p[1] != "off") {
          return absl::InvalidArgumentError(absl::StrCat("refine must be on or off in ", method));
        }
        c.mutable_refine()->set_mode(p[1] == "on" ? v1::REFINE_MODE_ON : v1::REFINE_MODE_OFF);
        continue;
      }
      if (p[0] == "resampling") {
        if (p[1] != "multinomial" && p[1] != "systematic") {
          return absl::InvalidArgumentError(
              absl::StrCat("resampling must be multinomial or systematic in ", method));
        }
        c.set_resampling(p[1] == "systematic" ? v1::RESAMPLING_SCHEME_SYSTEMATIC
                                              : v1::RESAMPLING_SCHEME_MULTINOMIAL);
        continue;
      }
      if (!absl::SimpleAtod(p[1], &v)) return absl::InvalidArgumentError(method);
      if (p[0] == "N")
        c.set_num_particles(static_cast<int>(v));
      else if (p[0] == "S")
        c.set_num_steps(static_cast<int>(v));
      else if (p[0] == "w") {
        c.set_guidance_weight(v);
        c.set_guidance_weight_set(true);
      } else if (p[0] == "eta") {
        c.set_churn_eta(v);
        c.set_churn_eta_set(true);
      } else if (p[0] == "lambda")
        c.set_lambda(v);
      else if (p[0] == "margin") {
        c.set_margin_m(v / 1000);
        c.set_margin_set(true);
      } else if (p[0] == "gate")
        c.set_gate_m(v / 1000);
      else if (p[0] == "tau")
        c.set_tau_m(v / 1000);
      else if (p[0] == "delta")
        c.set_delta_m(v / 1000);
      else if (p[0] == "refine_steps")
        c.mutable_refine()->set_steps(static_cast<int>(v));
      else if (p[0] == "refine_k")
        c.mutable_refine()->set_top_k(static_cast<int>(v));
      else
        return absl::InvalidArgumentError(absl::StrCat("unknown knob '", p[0], "'"));
    }
  }
  return c;
}

std::string MethodFileName(absl::string_view method) {
  std::string f(method);
  for (char& ch : f) {
    if (ch == '@' || ch == '=' || ch == ';' || ch == '+') ch = '_';
  }
  return f;
}

std::string PredictionFile(const std::string& out_dir, absl::string_view method, int seed) {
  const std::string suffix = seed == 1 ? "" : absl::StrCat(".seed", seed);
  return (std::filesystem::path(out_dir) / "predictions" /
          absl::StrCat(MethodFileName(method), suffix, ".jsonl"))
      .string();
}

}  // namespace negrasp::eval
