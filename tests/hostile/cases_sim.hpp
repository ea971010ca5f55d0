// Hostile cases of issue 24: merge and sim (included by hostile.cpp, inside its namespace, after its helpers).
#pragma once

void sim_cases(std::vector<Case>& v) {
  auto add = [&](Case c) { v.push_back(std::move(c)); };
  (void)add;
}
