#pragma once
// Writes 8-bit RGB images as PNG files with stb_image_write (Debian's libstb), so no tool keeps
// its own encoder. For the tools' debugging pictures (contact sheets, grasp renders); figures
// with text come from tools/eval/plot_results.py instead.
//
//   std::vector<uint8_t> rgb(3 * width * height, 255);   // row-major, top row first
//   RETURN_IF_ERROR(image::WriteRgbPng("out.png", width, height, rgb));

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/status.h"

namespace negrasp::image {

// REQUIRES: width, height > 0 and rgb.size() == 3 * width * height (else INVALID_ARGUMENT).
// NOT_FOUND when the file cannot be written (missing folder, no permission).
absl::Status WriteRgbPng(const std::string& path, int width, int height,
                         const std::vector<uint8_t>& rgb);

}  // namespace negrasp::image
