#include "png_image.hpp"

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace kneering::test {

std::array<int, 3> Image::rgb(int x, int y) const {
  const size_t i =
      (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * static_cast<size_t>(channels);
  if (channels < 3) return {data[i], data[i], data[i]};
  return {data[i], data[i + 1], data[i + 2]};
}

namespace {
Image from_reader(vtkPNGReader* reader) {
  Image im;
  reader->Update();
  vtkImageData* d = reader->GetOutput();
  int dims[3];
  d->GetDimensions(dims);
  im.width = dims[0];
  im.height = dims[1];
  im.channels = d->GetNumberOfScalarComponents();
  const auto* p = static_cast<const std::uint8_t*>(d->GetScalarPointer());
  im.data.assign(p,
                 p + static_cast<size_t>(im.width) * static_cast<size_t>(im.height) * static_cast<size_t>(im.channels));
  return im;
}
}  // namespace

Image read_png(const std::string& path) {
  if (!std::filesystem::exists(path)) return {};
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  if (!reader->CanReadFile(path.c_str())) return {};
  reader->SetFileName(path.c_str());
  return from_reader(reader);
}

Image decode_png(const std::vector<unsigned char>& png) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 8 || !std::equal(kSignature, kSignature + 8, png.begin())) return {};
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  reader->SetMemoryBuffer(png.data());
  reader->SetMemoryBufferLength(static_cast<vtkIdType>(png.size()));
  return from_reader(reader);
}

long differing_pixels(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  const Image ia = decode_png(a), ib = decode_png(b);
  const long n = static_cast<long>(ia.width) * ia.height;
  if (ia.width != ib.width || ia.height != ib.height || ia.width == 0) return std::max(n, 1L);
  long diff = 0;
  for (int y = 0; y < ia.height; ++y)
    for (int x = 0; x < ia.width; ++x) diff += ia.rgb(x, y) != ib.rgb(x, y);
  return diff;
}

bool is_background(const std::array<int, 3>& c) { return c[0] >= 250 && c[1] >= 250 && c[2] >= 250; }

bool is_coloured(const std::array<int, 3>& c) {
  const int hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
  return hi - lo >= 60;  // saturation; the grid (225 grey), text (dark grey) and white fail it
}

bool is_ring_orange(const std::array<int, 3>& c) {
  // kRingColor (0.93, 0.55, 0.13) under shading: red > green > blue, clearly saturated.
  return c[0] > c[1] && c[1] > c[2] && c[0] - c[2] >= 60 && c[0] >= 80;
}

std::string test_output_dir(const std::string& sub) {
  const std::filesystem::path dir = std::filesystem::path(KNEERING_TEST_OUT) / sub;
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace kneering::test
