// The bout loader on the project's mini bout asset: what it reads (body parts, hit volumes, mirror
// map, motion root, format version), that actors outlive a moved or dropped asset, and that every
// index and size read from the file is checked: hand-edited copies of the asset with one field made
// hostile each give a clear error, never a crash.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ringside/anim/actor.hpp"
#include "ringside/assets/bout_asset.hpp"

using namespace ringside;
using nlohmann::json;

namespace {

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

const std::string& mini_bytes() {
  static const std::string b = read(RINGSIDE_MINI_BOUT);
  return b;
}

// A GLB's JSON chunk and binary chunk, and back.
struct Glb {
  json doc;
  std::string bin;
};
Glb split(const std::string& glb) {
  std::uint32_t json_len = 0, bin_len = 0;
  std::memcpy(&json_len, glb.data() + 12, 4);
  Glb g;
  g.doc = json::parse(glb.substr(20, json_len));
  const size_t at = 20 + json_len;
  std::memcpy(&bin_len, glb.data() + at, 4);
  g.bin = glb.substr(at + 8, bin_len);
  return g;
}
std::string join(const Glb& g) {
  std::string text = g.doc.dump();
  while (text.size() % 4) text += ' ';
  std::string bin = g.bin;
  while (bin.size() % 4) bin += '\0';
  std::string out = "glTF";
  const auto u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size()));
  u32(static_cast<std::uint32_t>(text.size()));
  out += "JSON";
  out += text;
  u32(static_cast<std::uint32_t>(bin.size()));
  out.append("BIN\0", 4);
  out += bin;
  return out;
}

// Loads the mini asset with one edit to its JSON; returns the error text ("" when it loaded).
std::string load_edited(const std::function<void(json&)>& edit) {
  Glb g = split(mini_bytes());
  edit(g.doc);
  auto r = assets::load_bout_memory(join(g), "edited.glb");
  return r.ok() ? std::string() : r.error().format();
}

json& ringside_extras(json& doc) { return doc["extras"]["ringside"]; }
json& performer_extras(json& doc) { return doc["extras"]["ringside"]["performers"][0]; }

int plain_animation_accessor(const json& doc) { return doc["animations"][0]["samplers"][0]["input"].get<int>(); }

}  // namespace

TEST(Loader, MiniBoutCarriesTheBodyTheRuntimeNeeds) {
  auto r = assets::load_bout(RINGSIDE_MINI_BOUT);
  ASSERT_TRUE(r.ok()) << r.error().format();
  const auto& set = *r->performers[0].animation;
  EXPECT_EQ(r->format_version, assets::kBoutFormatVersion);
  EXPECT_EQ(set.clips.size(), 16u);
  EXPECT_EQ(r->performers[0].mesh->lods.size(), 3u);
  EXPECT_EQ(set.skeleton.names[set.root], "Hips");
  const char* expect[] = {"Head", "Chest", "Hips", "LeftHand", "RightHand", "LeftFoot", "RightFoot"};
  for (int p = 0; p < anim::kBodyPartCount; ++p) EXPECT_EQ(set.skeleton.names[set.body.nodes[p]], expect[p]) << p;
  ASSERT_EQ(set.body.mirror.size(), set.skeleton.size());
  EXPECT_EQ(set.skeleton.names[set.body.mirror[set.skeleton.find("LeftForeArm")]], "RightForeArm");
  EXPECT_EQ(set.skeleton.names[set.body.mirror[set.skeleton.find("RightToe")]], "LeftToe");
  EXPECT_EQ(set.body.mirror[set.skeleton.find("Neck")], set.skeleton.find("Neck"));
  ASSERT_EQ(set.body.volumes.size(), 7u);
  for (const auto& v : set.body.volumes) {
    EXPECT_GT(v.radius, 0.03f);
    EXPECT_LT(v.radius, 0.2f);
  }
  // The head volume sits about a head above the head joint, a glove just beyond the wrist.
  const auto& head = set.body.volumes[2];
  EXPECT_EQ(head.part, anim::BodyPart::Head);
  EXPECT_GT(head.a.y, 0.03f);
}

TEST(Loader, ActorsOutliveAMovedOrDroppedAsset) {
  auto r = assets::load_bout(RINGSIDE_MINI_BOUT);
  ASSERT_TRUE(r.ok());
  auto actor = assets::make_actor(r.value().performers[0]);
  ASSERT_TRUE(actor.ok());
  {
    assets::BoutAsset moved = std::move(r.value());
    assets::BoutAsset dropped = std::move(moved);
  }  // the only BoutAsset is gone; the actor shares the animation set
  ASSERT_TRUE(actor->perform(vocabulary::ActionId::Jab).ok());
  for (int i = 0; i < 50; ++i) actor->step(0.01f);
  EXPECT_GT(length(actor->world(anim::BodyPart::LeftFist).translation), 0.1f);
}

TEST(Loader, HostileEditsAreClearErrors) {
  ASSERT_EQ(load_edited([](json&) {}), "");  // the round trip itself loads
  const struct {
    const char* what;
    std::function<void(json&)> edit;
    const char* message;
  } cases[] = {
      {"accessor count near 2^62", [](json& d) { d["accessors"][plain_animation_accessor(d)]["count"] = 4611686018427387904ull; },
       "reads past its buffer"},
      {"accessor offset past its view", [](json& d) { d["accessors"][plain_animation_accessor(d)]["byteOffset"] = 1 << 30; },
       "outside its buffer view"},
      {"node skin out of range", [](json& d) { for (auto& n : d["nodes"]) if (n.contains("skin")) n["skin"] = 7; },
       "names a mesh or skin the file lacks"},
      {"node mesh out of range", [](json& d) { for (auto& n : d["nodes"]) if (n.contains("mesh")) n["mesh"] = 99; },
       "names a mesh or skin the file lacks"},
      {"MSFT_lod id out of range",
       [](json& d) { for (auto& n : d["nodes"]) if (n.contains("extensions")) n["extensions"]["MSFT_lod"]["ids"] = {12345}; },
       "MSFT_lod names node 12345"},
      {"primitive material out of range", [](json& d) { d["meshes"][0]["primitives"][0]["material"] = 50; },
       "names material 50"},
      {"old format version", [](json& d) { ringside_extras(d)["formatVersion"] = 1; }, "format version 1 is not the one"},
      {"format version of the wrong type", [](json& d) { ringside_extras(d)["formatVersion"] = "two"; }, "format version 0"},
      {"kind of the wrong type", [](json& d) { ringside_extras(d)["kind"] = 3; }, "not a bout asset"},
      {"body part naming no node", [](json& d) { performer_extras(d)["body"]["parts"]["head"] = "Tail"; },
       "head names 'Tail', which is not a skeleton node"},
      {"no hit volumes", [](json& d) { performer_extras(d)["body"]["hitVolumes"] = json::array(); }, "no hit volumes"},
      {"mirror pair of the wrong shape", [](json& d) { performer_extras(d)["body"]["mirror"][0] = "LeftArm"; }, "pair of node names"},
      {"a node paired twice",
       [](json& d) { performer_extras(d)["body"]["mirror"].push_back({"LeftArm", "Head"}); }, "paired twice"},
      {"motion root naming no node", [](json& d) { performer_extras(d)["motionRoot"] = "Nowhere"; }, "motionRoot names 'Nowhere'"},
      {"no performers", [](json& d) { ringside_extras(d).erase("performers"); }, "has no extras.ringside.performers"},
      {"a performer's root with a parent", [](json& d) { performer_extras(d)["root"] = 1; }, "has a parent"},
      {"a performer's clip out of range", [](json& d) { performer_extras(d)["clips"].push_back(999); }, "names animation 999"},
      {"a performer's mesh node without a mesh", [](json& d) { performer_extras(d)["mesh"] = 0; }, "has no skinned mesh node 0"},
      {"a performer listed twice", [](json& d) { ringside_extras(d)["performers"].push_back(performer_extras(d)); }, "listed twice"},
      {"a zero rest rotation", [](json& d) { d["nodes"][1]["rotation"] = {0, 0, 0, 0}; }, "has a zero rotation"},
      {"attribute weight of the wrong type",
       [](json& d) { d["animations"][0]["extras"]["ringside"]["attributes"]["skilled"] = "very"; }, ""},
  };
  for (const auto& c : cases) {
    const std::string err = load_edited(c.edit);
    if (std::string(c.message).empty()) {
      EXPECT_EQ(err, "") << c.what;  // ignored, not thrown
      continue;
    }
    EXPECT_NE(err.find("edited.glb: error:"), std::string::npos) << c.what << ": " << err;
    EXPECT_NE(err.find(c.message), std::string::npos) << c.what << ": " << err;
  }
}

TEST(Loader, NotABoutAssetAndMissingFilesAreDistinctErrors) {
  auto junk = assets::load_bout_memory("this is not glTF", "junk.glb");
  ASSERT_FALSE(junk.ok());
  EXPECT_EQ(junk.error().kind, ErrorKind::BadInput);
  auto missing = assets::load_bout("/nonexistent/bout.glb");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::Io);
  // An animation glTF that is not a bout: loads as an animation set, not as a bout.
  Glb g = split(mini_bytes());
  g.doc["extras"]["ringside"]["kind"] = "clips";
  const std::string clips = join(g);
  auto as_bout = assets::load_bout_memory(clips, "clips.glb");
  ASSERT_FALSE(as_bout.ok());
  EXPECT_NE(as_bout.error().format().find("clips.glb: error: not a bout asset"), std::string::npos);
  auto as_set = assets::load_animation_set_memory(clips, "clips.glb");
  ASSERT_TRUE(as_set.ok()) << as_set.error().format();
  EXPECT_EQ(as_set->clips.size(), 16u);
}
