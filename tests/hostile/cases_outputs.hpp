// Hostile cases of issue 24: shell, links, output-is-input, two-outputs, partial, wrap, nan, root (included by hostile.cpp, inside its namespace, after its helpers).
#pragma once

void outputs_cases(std::vector<Case>& v) {
  auto add = [&](Case c) { v.push_back(std::move(c)); };
  (void)add;
}
