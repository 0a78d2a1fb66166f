// The CPU Context2D device (plugins/render/common/raster_device_2d.hpp) against closed forms:
// the ink a shape leaves (the sum over pixels of 1 - value / 255 on white, drawn in black) is
// its area, for lines (width x length), rectangles and discs; clipping; alpha; text inside
// its computed bounds; no antialiasing when asked. No display needed.
//
// Tolerances: every pixel is rounded to 8 bits, at most 0.5 / 255 of ink off each, so a sum
// over n partly covered pixels is within n / 510 of the exact area (fully covered pixels are
// exact: 0). The coverage itself is exact for straight edges; a disc is a polygon whose chords
// stay within 0.01 px of the circle (stroke_geometry.cpp), at most 2 pi r 0.01 px^2 less.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include <vtkBrush.h>
#include <vtkContext2D.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkTextProperty.h>

#include <kinelab/error.hpp>

#include "context_paint.hpp"
#include "raster_device_2d.hpp"

namespace {

using kinelab_draw::RasterDevice2D;
using kinelab_draw::RgbImage;

class RasterDevice : public ::testing::Test {
 protected:
  RasterDevice() { start(true); }

  void start(bool antialias) {
    image_ = RgbImage{width, height, {}};
    device_->set_target(&image_, antialias);
    device_->clear_white();
    painter_->Begin(device_);
    pen("#000000", 1.0);
    painter_->GetBrush()->SetColor(0, 0, 0, 255);
  }
  ~RasterDevice() override { painter_->End(); }

  void pen(const char* hex, double width) { kinelab_draw::set_pen(painter_, hex, width); }
  void no_pen() { painter_->GetPen()->SetLineType(vtkPen::NO_PEN); }

  // Pixel (x, y) with y UP (Context2D's rows), red channel.
  int value(int x, int y) const {
    return image_.rgb[(static_cast<std::size_t>(height - 1 - y) * width + static_cast<std::size_t>(x)) * 3];
  }
  double ink(int x, int y) const { return 1.0 - value(x, y) / 255.0; }
  // Ink in [x0, x1) x [y0, y1), and how many of those pixels are partly covered.
  double ink_sum(int x0, int y0, int x1, int y1, int* partial = nullptr) const {
    double s = 0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        s += ink(x, y);
        n += (value(x, y) != 0 && value(x, y) != 255) ? 1 : 0;
      }
    if (partial) *partial = n;
    return s;
  }

  static constexpr int width = 120, height = 100;
  RgbImage image_;
  vtkNew<RasterDevice2D> device_;
  vtkNew<vtkContext2D> painter_;
};

// A horizontal line of width w from x = 20.5 to 100.5 (whole pixels 21..100 after VTK's
// half-pixel shift): every column between its ends holds exactly w of ink.
TEST_F(RasterDevice, AHorizontalLineHoldsItsWidthOfInkInEveryColumn) {
  for (const double w : {1.0, 1.5, 2.2, 3.7}) {
    start(true);
    pen("#000000", w);
    painter_->DrawLine(20.5f, 50.3f, 100.5f, 50.3f);
    for (int x = 25; x < 95; ++x) {
      int partial = 0;
      const double column = ink_sum(x, 0, x + 1, height, &partial);
      EXPECT_NEAR(column, w, partial / 510.0 + 1e-6) << "width " << w << ", column " << x;
    }
    EXPECT_EQ(ink_sum(0, 0, 20, height), 0.0) << "ink left of the line's butt end";
    EXPECT_EQ(ink_sum(101, 0, width, height), 0.0) << "ink right of the line's butt end";
  }
}

// A diagonal line: its ink is width x length (the butt-capped rectangle's area).
TEST_F(RasterDevice, ADiagonalLinesInkIsWidthTimesLength) {
  pen("#000000", 2.6);
  painter_->DrawLine(15.2f, 12.7f, 95.9f, 81.3f);
  int partial = 0;
  const double sum = ink_sum(0, 0, width, height, &partial);
  EXPECT_NEAR(sum, 2.6 * std::hypot(95.9 - 15.2, 81.3 - 12.7), partial / 510.0 + 1e-6);
}

TEST_F(RasterDevice, AFilledRectanglesInkIsItsArea) {
  no_pen();
  painter_->DrawRect(10.25f, 20.5f, 60.5f, 39.6f);
  int partial = 0;
  const double sum = ink_sum(0, 0, width, height, &partial);
  EXPECT_GT(partial, 0);
  EXPECT_NEAR(sum, 60.5 * 39.6, partial / 510.0 + 1e-6);
  // Whole pixels inside are fully covered: from x 10.25 - 0.5 .. 70.25, y 20 .. 59.6.
  EXPECT_EQ(value(12, 30), 0);
  EXPECT_EQ(value(69, 58), 0);
  EXPECT_EQ(value(71, 30), 255);
}

TEST_F(RasterDevice, ADiscsInkIsPiRSquared) {
  for (const double r : {3.0, 5.5, 12.3, 30.0}) {
    start(true);
    no_pen();
    painter_->DrawEllipse(60.4f, 50.7f, static_cast<float>(r), static_cast<float>(r));
    int partial = 0;
    const double sum = ink_sum(0, 0, width, height, &partial);
    EXPECT_NEAR(sum, std::numbers::pi * r * r, partial / 510.0 + 2 * std::numbers::pi * r * 0.01) << "r " << r;
  }
}

// An event dot: the brush's disc and the pen's ring of width 1.5 around it; drawn in white
// over a black disc the ring's ink is missing, its area 2 pi r w.
TEST_F(RasterDevice, AnOutlinedDiscsRingIsItsWidthAroundTheCircle) {
  no_pen();
  painter_->DrawEllipse(60.3f, 50.6f, 20.0f, 20.0f);  // black, r = 20: the background
  pen("#ffffff", 2.0);
  painter_->GetBrush()->SetColor(0, 0, 0, 0);  // no fill: only the white ring
  painter_->DrawEllipse(60.3f, 50.6f, 15.0f, 15.0f);
  int partial = 0;
  const double sum = ink_sum(0, 0, width, height, &partial);
  const double ring = std::numbers::pi * (16.0 * 16.0 - 14.0 * 14.0);
  EXPECT_NEAR(sum, std::numbers::pi * 400 - ring, partial / 510.0 + 2 * std::numbers::pi * 36 * 0.01);
}

TEST_F(RasterDevice, ClippingLeavesEveryPixelOutsideTheBoxUntouched) {
  int box[4] = {30, 20, 40, 35};  // x, y, width, height
  device_->SetClipping(box);
  device_->EnableClipping(true);
  pen("#000000", 6.0);
  painter_->DrawLine(-10.0f, -5.0f, 130.0f, 110.0f);
  painter_->DrawLine(0.0f, 40.0f, 120.0f, 40.0f);
  no_pen();
  painter_->DrawEllipse(50.0f, 40.0f, 45.0f, 45.0f);
  kinelab_draw::set_font(painter_, 14, false, VTK_TEXT_LEFT, VTK_TEXT_BOTTOM);
  painter_->GetTextProp()->SetColor(0, 0, 0);
  painter_->DrawString(5.0f, 30.0f, "clipped text");
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool inside = x >= 30 && x < 70 && y >= 20 && y < 55;
      if (inside) EXPECT_EQ(value(x, y), 0) << x << "," << y;  // the disc covers the whole box
      else ASSERT_EQ(value(x, y), 255) << "drawn outside the clip box at " << x << "," << y;
    }
  device_->EnableClipping(false);
  pen("#000000", 2.0);
  painter_->DrawLine(0.0f, 90.0f, 120.0f, 90.0f);
  EXPECT_EQ(value(5, 89), 0) << "clipping off again: drawn everywhere";
}

// Brush alpha 128 over white: 255 - 255 * 128 / 255 = 127 (exactly, rounded) inside.
TEST_F(RasterDevice, AHalfTransparentFillBlendsWithWhite) {
  no_pen();
  painter_->GetBrush()->SetColor(0, 0, 0, 128);
  painter_->DrawRect(10.5f, 10.5f, 30.0f, 30.0f);
  EXPECT_EQ(value(20, 20), 127);
  painter_->DrawRect(10.5f, 10.5f, 30.0f, 30.0f);  // twice: 127 * (1 - 128/255) = 63.2
  EXPECT_EQ(value(20, 20), 63);
}

// Text in every justification and turned 90 degrees lands inside its justified bounds, and
// leaves ink there.
TEST_F(RasterDevice, TextLandsInsideItsJustifiedBounds) {
  for (const int h : {VTK_TEXT_LEFT, VTK_TEXT_CENTERED, VTK_TEXT_RIGHT})
    for (const int v : {VTK_TEXT_BOTTOM, VTK_TEXT_CENTERED, VTK_TEXT_TOP})
      for (const double angle : {0.0, 90.0}) {
        start(true);
        kinelab_draw::set_font(painter_, 15, false, h, v, angle);
        painter_->GetTextProp()->SetColor(0, 0, 0);
        const float ax = 60.3f, ay = 50.8f;
        float b[4];
        painter_->ComputeJustifiedStringBounds("Ag[0]", b);
        ASSERT_GT(b[2], 0);
        ASSERT_GT(b[3], 0);
        if (angle == 0) EXPECT_GT(b[2], b[3]) << "a line of text is wider than high";
        else EXPECT_GT(b[3], b[2]) << "turned text is higher than wide";
        painter_->DrawString(ax, ay, "Ag[0]");
        const int x0 = static_cast<int>(std::floor(ax) + b[0]), y0 = static_cast<int>(std::floor(ay) + b[1]);
        const int x1 = x0 + static_cast<int>(b[2]), y1 = y0 + static_cast<int>(b[3]);
        ASSERT_TRUE(x0 >= 0 && y0 >= 0 && x1 <= width && y1 <= height) << "the test's text must fit the image";
        const double inside = ink_sum(x0, y0, x1, y1), all = ink_sum(0, 0, width, height);
        EXPECT_GT(inside, 20) << "h " << h << ", v " << v << ", angle " << angle;
        EXPECT_EQ(all, inside) << "ink outside the bounds; h " << h << ", v " << v << ", angle " << angle;
      }
}

// Without antialiasing every pixel is the pen's colour or untouched white.
TEST_F(RasterDevice, WithoutAntialiasingEveryPixelIsOneColour) {
  start(false);
  pen("#000000", 2.3);
  painter_->DrawLine(10.2f, 10.7f, 100.9f, 77.1f);
  no_pen();
  painter_->DrawEllipse(30.3f, 70.6f, 9.3f, 9.3f);
  int black = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      ASSERT_TRUE(value(x, y) == 0 || value(x, y) == 255) << value(x, y) << " at " << x << "," << y;
      black += value(x, y) == 0 ? 1 : 0;
    }
  // About the shapes' area (line 2.3 x 112.6, disc pi 9.3^2): each edge pixel in or out.
  EXPECT_NEAR(black, 2.3 * std::hypot(90.7, 66.4) + std::numbers::pi * 9.3 * 9.3, 60);
}

TEST_F(RasterDevice, WhatItCannotDrawIsAClearError) {
  try {
    painter_->DrawImage(0.0f, 0.0f, nullptr);
    FAIL() << "DrawImage drew nothing silently";
  } catch (const kinelab::DataError& e) {
    EXPECT_NE(std::string(e.what()).find("does not draw images"), std::string::npos) << e.what();
  }
  painter_->GetPen()->SetLineType(vtkPen::DASH_LINE);
  EXPECT_THROW(painter_->DrawLine(0.0f, 0.0f, 10.0f, 10.0f), kinelab::DataError);
}

}  // namespace
