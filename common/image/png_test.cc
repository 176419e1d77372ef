#include "common/image/png.h"

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <memory>

namespace negrasp::image {
namespace {

TEST(PngTest, WritesPixelsThatDecodeBack) {
  constexpr int kWidth = 5, kHeight = 3;
  std::vector<uint8_t> rgb(3 * kWidth * kHeight);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<uint8_t>(17 * i);
  const std::string path = ::testing::TempDir() + "/png_test.png";
  ASSERT_TRUE(WriteRgbPng(path, kWidth, kHeight, rgb).ok());
  int w = 0, h = 0, channels = 0;
  std::unique_ptr<uint8_t, void (*)(void*)> decoded(
      stbi_load(path.c_str(), &w, &h, &channels, /*desired_channels=*/3), &stbi_image_free);
  ASSERT_NE(decoded, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, kWidth);
  EXPECT_EQ(h, kHeight);
  EXPECT_EQ(channels, 3);
  EXPECT_EQ(std::vector<uint8_t>(decoded.get(), decoded.get() + rgb.size()), rgb);
}

TEST(PngTest, RejectsWrongSizesAndUnwritablePaths) {
  const std::vector<uint8_t> rgb(3 * 4, 0);
  EXPECT_EQ(WriteRgbPng("/tmp/x.png", 0, 4, rgb).code(), absl::StatusCode::kInvalidArgument);
  const absl::Status short_buffer = WriteRgbPng("/tmp/x.png", 4, 4, rgb);
  EXPECT_EQ(short_buffer.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(short_buffer.message(), "WriteRgbPng: 12 bytes for a 4 x 4 RGB image (48 expected)");
  EXPECT_EQ(WriteRgbPng("/nonexistent-dir/x.png", 2, 2, rgb).code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace negrasp::image
