#include "ringside/simreport/profiles.hpp"

#include <utility>

#include "ringside/annotations/lint.hpp"
#include "ringside/annotations/runtime_forms.hpp"
#include "ringside/infra/file_io.hpp"
#include "ringside/simreport/report.hpp"

namespace ringside::simreport {

using namespace ringside::behaviour;

namespace {

// Lints an annotation file and takes the runtime form lint built: lint and load share one path
// (runtime_forms.hpp), so what lint passes loads. The first error stops, at its line:col.
Result<pipeline::RuntimeForms> linted(const std::string& path, const char* kind, const char* what) {
  pipeline::RuntimeForms forms;
  auto lint = pipeline::lint_file(path, {}, &forms);
  if (!lint) return lint.error();
  if (auto refusal = pipeline::load_refusal(lint.value(), kind, what)) return Error{ErrorKind::BadInput, *refusal};
  return forms;
}

}  // namespace

Result<BoxerProfile> load_profile(const std::string& path, pipeline::Profile* source) {
  auto forms = linted(path, "profile", "a profile");
  if (!forms) return forms.error();
  if (source) *source = forms->profile->source;
  return forms->profile->boxer;
}

Result<IntentionTree> load_tree(const std::string& path) {
  if (path.empty()) return Error::usage("no intention tree file given (the shipped one is annotations/intention_tree.xml)");
  auto forms = linted(path, "intentionTree", "an intention tree");
  if (!forms) return forms.error();
  return std::move(*forms->tree);
}

Result<Tuning> load_tuning(const std::string& path) {
  if (path.empty()) return Error::usage("no tuning file given (the shipped one is annotations/tuning.xml)");
  auto forms = linted(path, "tuning", "a tuning file");
  if (!forms) return forms.error();
  return std::move(*forms->tuning);
}

pipeline::Profile with_learned_adjustments(const pipeline::Profile& source, const BoxerProfile& learned) {
  auto p = source;
  p.adjustments.clear();
  for (int k = 0; k < kConditionCount; ++k) p.adjustments.push_back({std::string(vocabulary::kConditions[k].name), round6(learned.adjustments[k]), 0});
  if (!p.learning.present) {
    const auto& l = learned.learning;
    p.learning = {true, round6(l.reward_step), round6(l.punish_step), round6(l.min_alpha), round6(l.max_alpha), 0};
  }
  return p;
}

}  // namespace ringside::simreport
