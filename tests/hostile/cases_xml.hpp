// Hostile cases of issue 24: slow-xml, causes, lint-load (included by hostile.cpp, inside its namespace, after its helpers).
#pragma once

void xml_cases(std::vector<Case>& v) {
  auto add = [&](Case c) { v.push_back(std::move(c)); };
  (void)add;
}
