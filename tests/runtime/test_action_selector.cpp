// The action selector alone (no Actor): its validation, the matrix product over a hand-built
// repertoire, the seeded generator and the perturbation, and every invalid input it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ringside/anim/action_selector.hpp"
#include "runtime_checks.hpp"

using namespace ringside;
using namespace ringside::anim;
using vocabulary::Attribute;

namespace {

// Jab clips 0, 1, 2 weighed towards energetic, tired and skilled; cross clip 3.
Repertoire hand_built() {
  const int na = attribute_count();
  Actionset jabs{"jab", {0, 1, 2}, std::vector<float>(3 * na, 0.0f)};
  jabs.weights[0 * na + int(Attribute::Energetic)] = 0.9f;
  jabs.weights[1 * na + int(Attribute::Tired)] = 0.8f;
  jabs.weights[2 * na + int(Attribute::Skilled)] = 0.6f;
  Repertoire r;
  r.add(jabs);
  r.add(Actionset{"cross", {3}, std::vector<float>(na, 0.0f)});
  return r;
}

}  // namespace

TEST(ActionSelector, CreateRefusesWhatItCannotChooseFrom) {
  const Repertoire r = hand_built();
  EXPECT_FALSE(ActionSelector::create(nullptr, 4, 1, 0).ok());
  EXPECT_FALSE(ActionSelector::create(&r, 3, 1, 0).ok()) << "clip 3 lies outside 3 clips";
  for (float bad : {-0.1f, std::nanf(""), INFINITY}) EXPECT_FALSE(ActionSelector::create(&r, 4, 1, bad).ok()) << bad;
  Repertoire empty_set;
  empty_set.add(Actionset{"jab", {}, {}});
  EXPECT_FALSE(ActionSelector::create(&empty_set, 4, 1, 0).ok());
  EXPECT_OK(ActionSelector::create(&r, 4, 1, 0));
}

TEST(ActionSelector, TheAttributesChooseTheClipByTheMatrixProduct) {
  const Repertoire r = hand_built();
  auto s = ActionSelector::create(&r, 4, 1, 0).value();
  s.set_attribute(Attribute::Energetic, 1);
  EXPECT_EQ(s.choose(ActionId::Jab).value(), 0);
  s.set_attribute(Attribute::Energetic, 0);
  s.set_attribute(Attribute::Tired, 1);
  EXPECT_EQ(s.choose(ActionId::Jab).value(), 1);
  ASSERT_OK(s.set_attribute(int(Attribute::Skilled), 2));
  EXPECT_EQ(s.attributes()[int(Attribute::Skilled)], 2.0f);
  EXPECT_EQ(s.choose(ActionId::Jab).value(), 2);
  EXPECT_EQ(s.choose(ActionId::Cross).value(), 3);
  EXPECT_EQ(s.find(ActionId::Cross), 1);
  EXPECT_EQ(s.choose_from(s.find(ActionId::Jab)), 2);
}

TEST(ActionSelector, TheSeedDecidesTiesUnderPerturbation) {
  const Repertoire r = hand_built();
  const auto run = [&](std::uint64_t seed) {
    auto s = ActionSelector::create(&r, 4, seed, 1.0f).value();  // perturbation outweighs the (zero) attributes
    std::vector<int> chosen;
    for (int i = 0; i < 40; ++i) chosen.push_back(s.choose(ActionId::Jab).value());
    return chosen;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(ActionSelector, InvalidInputsAreErrorsAndChangeNothing) {
  const Repertoire r = hand_built();
  auto s = ActionSelector::create(&r, 4, 1, 1.0f).value();
  auto twin = ActionSelector::create(&r, 4, 1, 1.0f).value();
  const auto missing = s.choose(ActionId::Uppercut);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().format().find("no Actionset for the action 'uppercut'"), std::string::npos) << missing.error().format();
  EXPECT_EQ(s.find(ActionId::Uppercut), -1);
  for (int bad : {-1, attribute_count()}) {
    const Status st = s.set_attribute(bad, 1);
    ASSERT_FALSE(st.ok()) << bad;
    EXPECT_NE(st.error().format().find("outside the"), std::string::npos) << st.error().format();
  }
  for (float a : s.attributes()) EXPECT_EQ(a, 0.0f);
  // The failed choice drew nothing: the generator is where its twin's is.
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s.choose(ActionId::Jab).value(), twin.choose(ActionId::Jab).value());
}
