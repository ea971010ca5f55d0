// Stick-figure contact sheets of a take: rows of poses, each drawn from the front, the side and
// above, so that a person can check cuts and annotations at a glance.
#pragma once

#include <string>
#include <vector>

#include "ringside/pictures/raster.hpp"
#include "ringside/mocap/take.hpp"

namespace ringside::pipeline {

struct SheetRow {
  std::string title;
  std::vector<double> times;  // seconds into the animation
  int animation = 0;
};

struct SheetOptions {
  int cell_height = 120;      // pixels; each view is as wide as it is tall
};

Image render_contact_sheet(const Take& take, const std::vector<SheetRow>& rows, const SheetOptions& options = {});

// Rows covering [from, to) of `animation` every `step` seconds, `columns` per row.
std::vector<SheetRow> rows_over_time(double from, double to, double step, int columns, int animation = 0);

}  // namespace ringside::pipeline
