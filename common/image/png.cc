#include "common/image/png.h"

#include <stb/stb_image_write.h>

#include "absl/strings/str_cat.h"

namespace negrasp::image {

absl::Status WriteRgbPng(const std::string& path, int width, int height,
                         const std::vector<uint8_t>& rgb) {
  if (width <= 0 || height <= 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("WriteRgbPng: size ", width, " x ", height, " is not positive"));
  }
  const size_t expected = size_t{3} * width * height;
  if (rgb.size() != expected) {
    return absl::InvalidArgumentError(absl::StrCat("WriteRgbPng: ", rgb.size(), " bytes for a ",
                                                   width, " x ", height, " RGB image (", expected,
                                                   " expected)"));
  }
  // stb reports only success or failure; failing to open the file is the one way it fails here.
  if (stbi_write_png(path.c_str(), width, height, /*comp=*/3, rgb.data(),
                     /*stride_in_bytes=*/3 * width) == 0) {
    return absl::NotFoundError(absl::StrCat("cannot write PNG '", path, "'"));
  }
  return absl::OkStatus();
}

}  // namespace negrasp::image
