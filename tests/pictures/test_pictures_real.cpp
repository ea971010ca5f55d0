// The contact sheet and plot draw figures of the real take.
#include <gtest/gtest.h>

#include "ringside/motion/features.hpp"
#include "ringside/pictures/contact_sheet.hpp"
#include "real_take.hpp"

using namespace ringside::pipeline;

TEST(Pictures, ContactSheetAndPlotDrawFigures) {
  Take t = ingested_take("Boxing_Toes.bvh");
  auto rows = rows_over_time(2.0, 3.0, 0.25, 4);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].times.size(), 4u);
  EXPECT_EQ(rows[1].times.size(), 1u);
  Image sheet = render_contact_sheet(t, rows, {.cell_height = 80});
  int left = 0, right = 0;
  for (int y = 0; y < sheet.height(); ++y)
    for (int x = 0; x < sheet.width(); ++x) {
      Rgb c = sheet.get(x, y);
      left += c.b == 200 && c.r == 30;
      right += c.r == 200 && c.g == 40;
    }
  EXPECT_GT(left, 200);   // blue left limbs
  EXPECT_GT(right, 200);  // red right limbs
  auto png = sheet.png();
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(std::string(png.begin() + 1, png.begin() + 4), "PNG");
  ASSERT_TRUE(sheet.write_png(test_out("sheet.png")).ok());
  auto b = find_body(t);
  Image plot = plot_features(compute_features(t, b.value()), 0, 5, 50);
  EXPECT_EQ(plot.width(), 110 + 250 + 10);
}
