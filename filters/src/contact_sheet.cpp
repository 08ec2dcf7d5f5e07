// Contact sheet layout and drawing (OpenCV resize and putText, kept private).
#include <inkwell/filters/contact_sheet.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <new>

namespace inkwell::filters {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.45;  // ~10 px cap height
constexpr double kMinFontScale = 0.25;

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN -> 0

/// The tile as opaque RGB over white (see contact_sheet.h).
cv::Mat display_rgb(const PlaneF& tile) {
  cv::Mat rgb(tile.height, tile.width, CV_32FC3);
  for (int y = 0; y < tile.height; ++y) {
    const float* src = tile.row(y);
    auto* dst = rgb.ptr<cv::Vec3f>(y);
    for (int x = 0; x < tile.width; ++x) {
      if (tile.channels == 1) {
        const float v = 1.0f - clamp01(src[x]);
        dst[x] = {v, v, v};
      } else {
        const float* px = src + static_cast<size_t>(x) * 4;
        const float under = 1.0f - clamp01(px[3]);
        dst[x] = {clamp01(px[0] + under), clamp01(px[1] + under), clamp01(px[2] + under)};
      }
    }
  }
  return rgb;
}

/// Anti-aliased text coverage (0..255) for the label strip, each line shrunk to fit the width.
cv::Mat label_coverage(const SheetLayout& l, const std::vector<std::string>& lines) {
  cv::Mat cover = cv::Mat::zeros(l.label_height, l.tile_width, CV_8U);
  if (l.label_height == 0) return cover;
  const int line_h = l.label_height / std::max<int>(1, static_cast<int>(lines.size()));
  int baseline = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    double scale = kFontScale * line_h / 16.0;
    const cv::Size sz = cv::getTextSize(lines[i], kFont, scale, 1, &baseline);
    if (sz.width > l.tile_width - 2) scale = std::max(kMinFontScale, scale * (l.tile_width - 2) / sz.width);
    const int y = static_cast<int>(i + 1) * line_h - std::max(2, line_h / 4);
    cv::putText(cover, lines[i], {1, y}, kFont, scale, cv::Scalar(255), 1, cv::LINE_AA);
  }
  return cover;
}

}  // namespace

Expected<SheetLayout> plan_sheet(int count, int width, int height, const ContactSheetParams& p) {
  if (count < 1) return Status::usage_error("contact sheet: no tiles");
  if (width < 1 || height < 1) {
    return Status::usage_error("contact sheet: tiles are " + std::to_string(width) + "x" + std::to_string(height));
  }
  if (p.max_width_px < 64) return Status::usage_error("contact sheet: max_width_px = " + std::to_string(p.max_width_px) + " is below 64");
  if (p.columns < 0) return Status::usage_error("contact sheet: columns = " + std::to_string(p.columns) + " is negative");
  if (p.gap_px < 0 || p.gap_px > 256) return Status::usage_error("contact sheet: gap_px = " + std::to_string(p.gap_px) + " is outside [0, 256]");
  if (p.label_lines < 0 || p.label_lines > 16) {
    return Status::usage_error("contact sheet: label_lines = " + std::to_string(p.label_lines) + " is outside [0, 16]");
  }
  if (p.line_height_px < 8 || p.line_height_px > 128) {
    return Status::usage_error("contact sheet: line_height_px = " + std::to_string(p.line_height_px) +
                               " is outside [8, 128]");
  }
  SheetLayout l;
  l.count = count;
  l.columns = p.columns > 0 ? std::min(p.columns, count) : static_cast<int>(std::ceil(std::sqrt(double(count))));
  l.rows = (count + l.columns - 1) / l.columns;
  l.gap = p.gap_px;
  const double room = double(p.max_width_px) - double(l.columns + 1) * l.gap;
  const double full = double(l.columns) * width;
  l.scale = full <= room ? 1.0 : std::max(room, double(l.columns)) / full;
  l.tile_width = std::max(1, static_cast<int>(std::floor(width * l.scale)));
  l.tile_height = std::max(1, static_cast<int>(std::lround(height * l.scale)));
  l.label_height = p.label_lines * p.line_height_px;
  l.width = l.columns * l.tile_width + (l.columns + 1) * l.gap;
  l.height = l.rows * (l.tile_height + l.label_height) + (l.rows + 1) * l.gap;
  return l;
}

PlaneF blank_sheet(const SheetLayout& l) { return PlaneF(l.width, l.height, 4, 1.0f); }

Status place_tile(PlaneF& sheet, const SheetLayout& l, int index, const PlaneF& tile,
                  const std::vector<std::string>& label_lines) {
  if (index < 0 || index >= l.count) {
    return Status::usage_error("contact sheet: tile " + std::to_string(index) + " of " + std::to_string(l.count));
  }
  if (sheet.channels != 4 || !sheet.same_size(l.width, l.height)) {
    return Status::usage_error("contact sheet: the sheet does not match its layout");
  }
  if ((tile.channels != 1 && tile.channels != 4) || tile.empty() ||
      tile.data.size() != tile.pixel_count() * tile.channels) {
    return Status::usage_error("contact sheet: tile " + std::to_string(index) + " has " +
                               std::to_string(tile.channels) + " channels; expects 1 (mask) or 4 (RGBA)");
  }
  const int expect_w = std::max(1, static_cast<int>(std::floor(tile.width * l.scale)));
  if (expect_w != l.tile_width) {
    return Status::usage_error("contact sheet: tile " + std::to_string(index) + " is " + std::to_string(tile.width) +
                               "x" + std::to_string(tile.height) + ", not the size the sheet was planned for");
  }
  try {
    cv::Mat rgb = display_rgb(tile);
    if (rgb.cols != l.tile_width || rgb.rows != l.tile_height) {
      cv::Mat small;
      cv::resize(rgb, small, cv::Size(l.tile_width, l.tile_height), 0, 0, cv::INTER_AREA);
      rgb = small;
    }
    const cv::Mat text = label_coverage(l, label_lines);
    const int x0 = l.gap + (index % l.columns) * (l.tile_width + l.gap);
    const int y0 = l.gap + (index / l.columns) * (l.tile_height + l.label_height + l.gap);
    for (int y = 0; y < l.tile_height + l.label_height; ++y) {
      float* dst = sheet.row(y0 + y) + static_cast<size_t>(x0) * 4;
      for (int x = 0; x < l.tile_width; ++x) {
        float* px = dst + static_cast<size_t>(x) * 4;
        if (y < l.tile_height) {
          const cv::Vec3f& c = rgb.at<cv::Vec3f>(y, x);
          px[0] = c[0], px[1] = c[1], px[2] = c[2];
        } else {
          const float ink = text.at<std::uint8_t>(y - l.tile_height, x) / 255.0f;
          for (int k = 0; k < 3; ++k) px[k] *= 1.0f - ink;
        }
        px[3] = 1.0f;
      }
    }
  } catch (const cv::Exception& e) {
    return Status::internal_error(std::string("contact sheet: OpenCV: ") + e.what());
  } catch (const std::bad_alloc&) {
    return Status::input_error("contact sheet: out of memory");
  }
  return {};
}

}  // namespace inkwell::filters
